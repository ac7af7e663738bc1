// vision::find_table_region (table_region.hpp): the largest smooth region of one colour.
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <numeric>
#include <vector>

#include "graspack/io/error.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/table_region.hpp"

namespace graspack::vision {
namespace {

struct Cells {
  int cols = 0, rows = 0;
  std::vector<cv::Vec3f> colour;  ///< mean BGR per cell
  std::vector<float> texture;     ///< standard deviation of the grey level per cell
};

Cells cells_of(const cv::Mat& bgr, int f) {
  Cells c{bgr.cols / f, bgr.rows / f, {}, {}};
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  for (int y = 0; y < c.rows; ++y)
    for (int x = 0; x < c.cols; ++x) {
      const cv::Rect r(x * f, y * f, f, f);
      cv::Scalar mean, sd;
      cv::meanStdDev(grey(r), mean, sd);
      const cv::Scalar m = cv::mean(bgr(r));
      c.colour.emplace_back(static_cast<float>(m[0]), static_cast<float>(m[1]), static_cast<float>(m[2]));
      c.texture.push_back(static_cast<float>(sd[0]));
    }
  return c;
}

int root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}

bool alike(const cv::Vec3f& a, const cv::Vec3f& b) {
  constexpr float kSameColour = 0.04f;  // shading across a table changes its colour slowly, cell to cell
  for (int k = 0; k < 3; ++k)
    if (std::abs(a[k] - b[k]) > kSameColour * std::max(8.f, 0.5f * (a[k] + b[k]))) return false;
  return true;
}

/// The cells of the largest region of smooth, alike neighbours (CV_8U, one pixel per cell).
cv::Mat largest_smooth_region(const Cells& c) {
  std::vector<float> sorted = c.texture;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 4), sorted.end());
  const float smooth = std::max(2.5f, 2 * sorted[sorted.size() / 4]);  // the smoothest quarter sets what smooth is
  const auto index = [&](int x, int y) { return y * c.cols + x; };
  const auto is_smooth = [&](int i) { return c.texture[static_cast<std::size_t>(i)] <= smooth; };
  std::vector<int> parent(c.texture.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int y = 0; y < c.rows; ++y)
    for (int x = 0; x < c.cols; ++x) {
      const int i = index(x, y);
      if (!is_smooth(i)) continue;
      for (const int j : {x + 1 < c.cols ? index(x + 1, y) : -1, y + 1 < c.rows ? index(x, y + 1) : -1})
        if (j >= 0 && is_smooth(j) && alike(c.colour[static_cast<std::size_t>(i)], c.colour[static_cast<std::size_t>(j)]))
          parent[static_cast<std::size_t>(root(parent, i))] = root(parent, j);
    }
  std::vector<int> size(parent.size(), 0);
  int best = -1;
  for (int i = 0; i < static_cast<int>(parent.size()); ++i) {
    if (!is_smooth(i)) continue;
    const int r = root(parent, i);
    if (++size[static_cast<std::size_t>(r)] > (best < 0 ? 0 : size[static_cast<std::size_t>(best)])) best = r;
  }
  cv::Mat region = cv::Mat::zeros(c.rows, c.cols, CV_8U);
  for (int i = 0; best >= 0 && i < static_cast<int>(parent.size()); ++i)
    if (is_smooth(i) && root(parent, i) == best) region.at<std::uint8_t>(i / c.cols, i % c.cols) = 255;
  return region;
}

/// The region with its holes (what lies on it) filled.
cv::Mat filled(const cv::Mat& region) {
  cv::Mat outside = cv::Mat::zeros(region.rows + 2, region.cols + 2, CV_8U);
  region.copyTo(outside(cv::Rect(1, 1, region.cols, region.rows)));
  cv::floodFill(outside, cv::Point(0, 0), cv::Scalar(128));
  return outside(cv::Rect(1, 1, region.cols, region.rows)) != 128;
}

}  // namespace

cv::Mat find_table_region(const cv::Mat& bgr, const std::string& what) {
  const int f = ModellerParams{}.coarse_factor;
  const Cells c = cells_of(bgr, f);
  cv::Mat cells = filled(largest_smooth_region(c));
  const int found = cv::countNonZero(cells);
  if (10 * found < c.cols * c.rows)
    throw io::InputError(what, 0, fmt::format("no table region found: the largest smooth region of one colour covers {:.0f} % of "
                                              "the photo, under the 10 % a table takes; give it as a polygon or a mask",
                                              100.0 * found / (c.cols * c.rows)));
  // One cell in from its edge: the edge's cells mix the table with what lies beyond it.
  cv::erode(cells, cells, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}), {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::Mat mask;
  cv::resize(cells, mask, cv::Size(c.cols * f, c.rows * f), 0, 0, cv::INTER_NEAREST);
  cv::Mat full = cv::Mat::zeros(bgr.size(), CV_8U);
  mask.copyTo(full(cv::Rect(0, 0, mask.cols, mask.rows)));
  return full;
}

}  // namespace graspack::vision
