#include "dim_objects.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace graspack::vision::detail {
namespace {

/// Brightness relative to the table: the channels' mean of pixel / table - 1.
float brightness(const std::uint8_t* px, const float* inv) {
  return (px[0] * inv[0] + px[1] * inv[1] + px[2] * inv[2]) * (1.f / 3.f) - 1.f;
}

/// The coarse cells unlike the table in brightness by more than `low` (not
/// dark enough for the colour test: steel reflects darker and brighter
/// than the board), which it did not find: where a dim object may lie.
cv::Mat dim_cells(const cv::Mat& coarse, const TableModel& table, const cv::Mat& detected, const cv::Mat& region_cells,
                  float low, float dark) {
  cv::Mat dim = cv::Mat::zeros(coarse.size(), CV_8U);
  for (int y = 0; y < coarse.rows; ++y)
    for (int x = 0; x < coarse.cols; ++x) {
      if (detected.at<std::uint8_t>(y, x) || (!region_cells.empty() && !region_cells.at<std::uint8_t>(y, x))) continue;
      const float m = brightness(coarse.ptr<std::uint8_t>(y) + 3 * x, table.at(x, y));
      if (std::abs(m) > low && m > -dark) dim.at<std::uint8_t>(y, x) = 255;
    }
  return dim;
}

/// Brightness of every pixel of `roi` relative to the table.
cv::Mat brightness_field(const cv::Mat& bgr, const TableModel& table, int f, const cv::Rect& roi) {
  cv::Mat m(roi.size(), CV_32F);
  for (int y = 0; y < roi.height; ++y) {
    const std::uint8_t* px = bgr.ptr<std::uint8_t>(roi.y + y) + 3 * roi.x;
    float* out = m.ptr<float>(y);
    for (int x = 0; x < roi.width; ++x) out[x] = brightness(px + 3 * x, table.at((roi.x + x) / f, (roi.y + y) / f));
  }
  return m;
}


/// Pixels on a step edge: a gradient of at least `least` per pixel at sigma
/// 1 that is `ratio` times the gradient at sigma 3.
cv::Mat step_edges(const cv::Mat& m, float least, double ratio) {
  const cv::Mat g1 = gradient_at(m, 1.0), g3 = gradient_at(m, 3.0);
  cv::Mat steep = g1 >= least, sharp;
  cv::Mat scaled = g3 * ratio;
  cv::compare(g1, scaled, sharp, cv::CMP_GE);
  return steep & sharp;
}

/// The regions the step edges enclose (gaps of a pixel or two bridged),
/// touching this component's cells and unlike the table on the whole: what
/// a shadow's soft edge leaves open is not enclosed.
cv::Mat enclosed_regions(const cv::Mat& m, const cv::Mat& edges, const cv::Mat& own, float low, const DimObjectParams& p) {
  const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  cv::Mat walls;
  cv::morphologyEx(edges, walls, cv::MORPH_CLOSE, k5);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(~walls, labels, stats, centroids, 4, CV_32S);
  cv::Mat out = cv::Mat::zeros(m.size(), CV_8U);
  for (int i = 1; i < n; ++i) {
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    if (x == 0 || y == 0 || x + w == m.cols || y + h == m.rows) continue;  // open to the outside
    if (stats.at<int>(i, cv::CC_STAT_AREA) < p.min_area_px / 2) continue;
    cv::Mat region = labels == i;
    if (cv::countNonZero(region & own) == 0) continue;  // another component's, found from there
    if (cv::mean(cv::abs(m), region)[0] < low) continue;  // a loop of the table's own texture
    cv::Mat grown;
    cv::dilate(region, grown, k5);
    out |= region | (grown & walls);
  }
  return out;
}

}  // namespace

float mean_brightness(const cv::Mat& bgr, const TableModel& table, int f, const cv::Rect& roi, const cv::Mat& mask) {
  double sum = 0;
  int n = 0;
  for (int y = 0; y < mask.rows; y += 2)
    for (int x = 0; x < mask.cols; x += 2)
      if (mask.at<std::uint8_t>(y, x)) {
        sum += brightness(bgr.ptr<std::uint8_t>(roi.y + y) + 3 * (roi.x + x), table.at((roi.x + x) / f, (roi.y + y) / f));
        ++n;
      }
  return n ? static_cast<float>(sum / n) : 0.f;
}

std::vector<DimObject> find_dim_objects(const cv::Mat& bgr, const cv::Mat& coarse, const TableModel& table, int f,
                                        const cv::Mat& detected, const cv::Mat& region_cells, const DimObjectParams& p) {
  // The least dimming that is not the table's own variation, and the half
  // of it where an outline is cut.
  const float low = static_cast<float>(std::max(0.08, 6 * table.sigma_m_coarse));
  const cv::Mat cells = dim_cells(coarse, table, detected, region_cells, low, static_cast<float>(p.dark_threshold));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(cells, labels, stats, centroids, 8, CV_32S);
  std::vector<DimObject> out;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) * f * f < p.min_area_px) continue;
    // The cells' box and two cells around, where the outline lies.
    const cv::Rect cellbox(stats.at<int>(i, cv::CC_STAT_LEFT) - 2, stats.at<int>(i, cv::CC_STAT_TOP) - 2,
                           stats.at<int>(i, cv::CC_STAT_WIDTH) + 4, stats.at<int>(i, cv::CC_STAT_HEIGHT) + 4);
    const cv::Rect roi = cv::Rect(cellbox.x * f, cellbox.y * f, cellbox.width * f, cellbox.height * f) &
                         cv::Rect(0, 0, bgr.cols, bgr.rows);
    const cv::Mat m = brightness_field(bgr, table, f, roi);
    const cv::Mat edges = step_edges(m, low / 4, p.sharp_ratio);
    // This component's cells at full resolution.
    // (The cells cover the image only to a multiple of f: pixels past them belong to no cell.)
    cv::Mat own = cv::Mat::zeros(roi.size(), CV_8U);
    for (int cy = roi.y / f; cy * f < roi.y + roi.height && cy < labels.rows; ++cy)
      for (int cx = roi.x / f; cx * f < roi.x + roi.width && cx < labels.cols; ++cx)
        if (labels.at<int>(cy, cx) == i) own(cv::Rect(cx * f - roi.x, cy * f - roi.y, f, f) & cv::Rect(0, 0, roi.width, roi.height)).setTo(255);
    cv::Mat mask = enclosed_regions(m, edges, own, low, p);
    if (cv::countNonZero(mask) < p.min_area_px) continue;
    const float mean = static_cast<float>(cv::mean(m, mask)[0]);
    out.push_back({roi, std::move(mask), mean});
  }
  return out;
}

cv::Mat gradient_at(const cv::Mat& m, double sigma) {
  cv::Mat s, gx, gy, g;
  cv::GaussianBlur(m, s, cv::Size(0, 0), sigma);
  cv::Sobel(s, gx, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(s, gy, CV_32F, 0, 1, 3, 1.0 / 8);
  cv::magnitude(gx, gy, g);
  return g;
}

}  // namespace graspack::vision::detail
