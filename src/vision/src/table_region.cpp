#include "graspack/vision/table_region.hpp"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <vector>

#include "graspack/io/error.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/shapes.hpp"

namespace graspack::vision {
namespace {

double number(const std::string& s, const std::string& what, const std::string& token) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    throw io::InputError(what, 0, fmt::format("'{}' is not a vertex x,y in pixels", token));
  return v;
}

cv::Mat polygon_region(const std::string& spec, int width, int height, const std::string& what) {
  Polygon2 poly;
  std::size_t i = 0;
  while (i < spec.size()) {
    while (i < spec.size() && (spec[i] == ' ' || spec[i] == ';' || spec[i] == '\t')) ++i;
    if (i >= spec.size()) break;
    std::size_t j = i;
    while (j < spec.size() && spec[j] != ' ' && spec[j] != ';' && spec[j] != '\t') ++j;
    const std::string token = spec.substr(i, j - i);
    const std::size_t comma = token.find(',');
    if (comma == std::string::npos) throw io::InputError(what, 0, fmt::format("'{}' is not a vertex x,y in pixels", token));
    const double x = number(token.substr(0, comma), what, token), y = number(token.substr(comma + 1), what, token);
    if (x < 0 || y < 0 || x > width - 1 || y > height - 1)
      throw io::InputError(what, 0, fmt::format("vertex {} ({}) lies outside the {} x {} image", poly.size() + 1, token, width, height));
    poly.emplace_back(x, y);
    i = j;
  }
  if (poly.size() < 3) throw io::InputError(what, 0, fmt::format("a region needs at least 3 vertices x,y, got {}", poly.size()));
  if (const std::string problem = polygon_problem(poly); !problem.empty()) throw io::InputError(what, 0, "the region: " + problem);
  std::vector<cv::Point> pts;
  for (const auto& v : poly) pts.emplace_back(static_cast<int>(std::lround(v.x())), static_cast<int>(std::lround(v.y())));
  cv::Mat mask = cv::Mat::zeros(height, width, CV_8U);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255));
  return mask;
}

cv::Mat mask_region(const std::string& path, int width, int height) {
  const cv::Mat img = read_image(path, ImageMode::unchanged);
  if (img.cols != width || img.rows != height)
    throw io::InputError(path, 0, fmt::format("the mask is {} x {} px, the photo {} x {}", img.cols, img.rows, width, height));
  std::vector<cv::Mat> channels;
  cv::split(img, channels);
  cv::Mat mask = cv::Mat::zeros(height, width, CV_8U);
  for (const cv::Mat& c : channels) mask |= c != 0;
  return mask;
}

}  // namespace

cv::Mat parse_table_region(const std::string& spec, const cv::Mat& bgr, const std::string& what) {
  const int width = bgr.cols, height = bgr.rows;
  const bool found = spec == kAutoTableRegion, file = !found && spec.find(',') == std::string::npos;
  if (file && !std::filesystem::exists(spec))
    throw io::InputError(spec, 0, "no such mask file (a region is auto, a file or vertices x,y x,y ...)");
  const cv::Mat mask = found ? find_table_region(bgr, what) : file ? mask_region(spec, width, height) : polygon_region(spec, width, height, what);
  // As the modeller counts: the cells whose sample pixel (every 8th) is table.
  const int f = ModellerParams{}.coarse_factor;
  int cells = 0;
  for (int cy = 0; cy < height / f; ++cy)
    for (int cx = 0; cx < width / f; ++cx) cells += mask.at<std::uint8_t>(cy * f + f / 2, cx * f + f / 2) != 0;
  if (cells < kMinTableCells)
    throw io::InputError(file ? spec : what, 0, fmt::format("the table region holds {} detection cells of {} px; the table's colour needs "
                                                          "at least {} (about {} x {} px)",
                                                          cells, f, kMinTableCells, 8 * f, 8 * f));
  return mask;
}

}  // namespace graspack::vision
