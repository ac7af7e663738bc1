#include "graspack/vision/outline_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/vision/modeller.hpp"
#include "outline_json.hpp"

namespace graspack::vision {
namespace {

std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

bool is_image(const std::string& ext) {
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff";
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

Polygon2 points_of(const nlohmann::json& j, const std::string& src, const std::string& what) {
  if (!j.is_array()) throw io::InputError(src, 0, what + ": expected an array of [x, y] points (mm)");
  Polygon2 p;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const auto& q = j[i];
    if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number())
      throw io::InputError(src, 0, fmt::format("{}[{}]: expected [x, y] in mm", what, i));
    p.emplace_back(q[0].get<double>(), q[1].get<double>());
  }
  return p;
}

}  // namespace

void check_outline(const ShapeSpec& spec, const std::string& source, const std::string& what) {
  if (spec.outline.empty()) throw io::InputError(source, 0, what + ": no outline");
  for (std::size_t i = 0; i < spec.outline.size(); ++i)
    if (const std::string e = polygon_problem(spec.outline[i]); !e.empty())
      throw io::InputError(source, 0, fmt::format("{}: outline{}: {}", what, spec.outline.size() > 1 ? fmt::format(" {}", i + 1) : "", e));
  for (std::size_t i = 0; i < spec.outline_holes.size(); ++i)
    if (const std::string e = polygon_problem(spec.outline_holes[i]); !e.empty())
      throw io::InputError(source, 0, fmt::format("{}: hole {}: {}", what, i + 1, e));
  for (std::size_t i = 0; i < spec.outline_holes.size(); ++i)
    if (const std::string e = hole_problem(spec.outline, spec.outline_holes[i]); !e.empty())
      throw io::InputError(source, 0, fmt::format("{}: hole {}: {}", what, i + 1, e));
  for (const auto* set : {&spec.outline, &spec.outline_holes})
    for (const auto& p : *set)
      for (const auto& v : p)
        if (std::fabs(v.x()) > 1000 || std::fabs(v.y()) > 1000)
          throw io::InputError(source, 0, what + ": a vertex lies more than 1000 mm from the object's origin");
}

ShapeSpec polygon_from_json(const nlohmann::json& j, const std::string& path, const std::string& what) {
  ShapeSpec s;
  s.name = "polygon";
  s.label = stem(path);
  if (j.is_array()) {
    s.outline = {points_of(j, path, what + " points")};
  } else if (j.is_object() && j.contains("points_mm")) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "points_mm" && it.key() != "holes_mm") throw io::InputError(path, 0, what + ": unknown key '" + it.key() + "'");
    s.outline = {points_of(j["points_mm"], path, what + ".points_mm")};
    if (j.contains("holes_mm")) {
      if (!j["holes_mm"].is_array()) throw io::InputError(path, 0, what + ".holes_mm: expected an array of polygons");
      for (std::size_t i = 0; i < j["holes_mm"].size(); ++i)
        s.outline_holes.push_back(points_of(j["holes_mm"][i], path, fmt::format("{}.holes_mm[{}]", what, i)));
    }
  } else {
    throw io::InputError(path, 0, what + ": expected {\"points_mm\": [[x, y], ...]} or an array of points");
  }
  check_outline(s, path, what);
  return s;
}

ShapeSpec polygon_from_file(const std::string& path) {
  const io::TextFile f = io::TextFile::read(path, std::size_t{16} << 20);
  const std::string ext = lower_ext(path);
  if (ext == ".json") {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(f.text());
    } catch (const nlohmann::json::exception& e) {
      throw io::InputError(path, 0, fmt::format("malformed JSON: {}", e.what()));
    }
    return polygon_from_json(j, path, "object '" + stem(path) + "'");
  }
  ShapeSpec s;
  s.name = "polygon";
  s.label = stem(path);
  {
    // CSV: x,y per line; a blank line closes a polygon (the next ones are holes).
    std::vector<Polygon2> polys(1);
    long line = 0;
    const std::string& text = f.text();
    for (std::size_t at = 0; at <= text.size();) {
      const std::size_t end = std::min(text.find('\n', at), text.size());
      std::string l = text.substr(at, end - at);
      at = end + 1;
      ++line;
      if (end == text.size() && l.empty()) break;
      while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.pop_back();
      if (l.empty()) {
        if (!polys.back().empty()) polys.emplace_back();
        continue;
      }
      const auto comma = l.find(',');
      double x = 0, y = 0;
      std::size_t used = 0, used2 = 0;
      try {
        if (comma == std::string::npos) throw std::invalid_argument("");
        x = std::stod(l.substr(0, comma), &used);
        y = std::stod(l.substr(comma + 1), &used2);
      } catch (const std::exception&) {
        // A header is a first line that does not start like a number
        // ("x_mm,y_mm"); "1e400,0" is a bad point, not a header.
        const auto first = l.find_first_not_of(" \t");
        const bool numeric = first != std::string::npos && std::string_view("0123456789+-.").find(l[first]) != std::string_view::npos;
        if (line == 1 && !numeric) continue;
        throw io::InputError(path, line, fmt::format("expected x_mm,y_mm, got '{}'", l.substr(0, 60)));
      }
      if (used != comma || used2 != l.size() - comma - 1 || !std::isfinite(x) || !std::isfinite(y))
        throw io::InputError(path, line, fmt::format("expected two finite numbers x_mm,y_mm, got '{}'", l.substr(0, 60)));
      polys.back().emplace_back(x, y);
    }
    if (polys.back().empty()) polys.pop_back();
    if (polys.empty()) throw io::InputError(path, 0, "no points");
    s.outline = {polys.front()};
    s.outline_holes.assign(polys.begin() + 1, polys.end());
  }
  check_outline(s, path, "object '" + s.label + "'");
  return s;
}

ShapeSpec polygon_from_mask(const std::string& path, double length_mm) {
  if (!(std::isfinite(length_mm) && length_mm > 0 && length_mm <= 1000))
    throw io::InputError(path, 0, fmt::format("length_mm must be in (0, 1000], got {}", length_mm));
  if (!std::filesystem::exists(path)) throw io::InputError(path, 0, "no such file");
  const cv::Mat img = read_image(path, ImageMode::unchanged);
  cv::Mat mask;
  if (img.channels() == 4) {
    std::vector<cv::Mat> ch;
    cv::split(img, ch);
    mask = ch[3] >= 128;
  } else {
    cv::Mat grey;
    if (img.channels() == 3) cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    else img.convertTo(grey, CV_8U, img.depth() == CV_16U ? 1.0 / 256 : 1.0);
    // The border's brightness is the background's.
    double sum = 0;
    int n = 0;
    for (int x = 0; x < grey.cols; ++x) {
      sum += grey.at<uchar>(0, x) + grey.at<uchar>(grey.rows - 1, x);
      n += 2;
    }
    for (int y = 0; y < grey.rows; ++y) {
      sum += grey.at<uchar>(y, 0) + grey.at<uchar>(y, grey.cols - 1);
      n += 2;
    }
    mask = sum / n >= 128 ? grey < 128 : grey >= 128;
  }
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> tree;
  cv::findContours(mask, contours, tree, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  int best = -1;
  double best_area = 0;
  for (std::size_t i = 0; i < contours.size(); ++i)
    if (tree[i][3] < 0 && cv::contourArea(contours[i]) > best_area) {
      best_area = cv::contourArea(contours[i]);
      best = static_cast<int>(i);
    }
  if (best < 0 || best_area < 9) throw io::InputError(path, 0, "no object in the mask (a blob of at least 3 x 3 pixels)");
  std::vector<cv::Point2f> pts;
  for (const cv::Point& p : contours[static_cast<std::size_t>(best)]) pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  const Box box = min_area_box(pts);
  const double k = length_mm / box.w;
  // Image y points down; the footprint keeps the silhouette's handedness as the camera sees it.
  const auto to_mm = [&](const std::vector<cv::Point>& c) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(c, simple, 0.5, true);
    Polygon2 p;
    for (const cv::Point& q : simple) p.emplace_back(k * (q.x - box.cx), k * (q.y - box.cy));
    return p;
  };
  ShapeSpec s;
  s.name = "polygon";
  s.label = stem(path);
  s.outline = {to_mm(contours[static_cast<std::size_t>(best)])};
  for (int h = tree[static_cast<std::size_t>(best)][2]; h >= 0; h = tree[static_cast<std::size_t>(h)][0])
    if (cv::contourArea(contours[static_cast<std::size_t>(h)]) >= 4) {
      Polygon2 hole = to_mm(contours[static_cast<std::size_t>(h)]);
      if (polygon_problem(hole).empty() && hole_problem(s.outline, hole).empty()) s.outline_holes.push_back(std::move(hole));
    }
  check_outline(s, path, "object '" + s.label + "'");
  return s;
}

ShapeSpec shape_from_file(const std::string& path, double mask_length_mm) {
  const std::string ext = lower_ext(path);
  if (is_image(ext)) return polygon_from_mask(path, mask_length_mm);
  if (ext == ".csv" || ext == ".json") return polygon_from_file(path);
  throw io::InputError(path, 0, "unknown object file type (expected .csv, .json or an image)");
}

std::vector<std::string> object_files(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw io::InputError(dir, 0, "not a folder");
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = lower_ext(e.path().string());
    if (is_image(ext) || ext == ".csv" || ext == ".json") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw io::InputError(dir, 0, "no object files (.csv, .json or images) in the folder");
  return out;
}

}  // namespace graspack::vision
