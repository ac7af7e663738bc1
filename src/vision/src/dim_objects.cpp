#include "dim_objects.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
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

/// The least dimming the dim stage looks at: more than the table's own variation.
float dim_low(const TableModel& table) { return static_cast<float>(std::max(0.08, 6 * table.sigma_m_coarse)); }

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
/// 1 that is `ratio` times the gradient at sigma 3. With `above_noise` the
/// gradient must also be thrice the median of the region's (most of it is
/// table, so the median is the noise's): a faint object's `least` can lie
/// below the noise, whose fine grain passes the ratio.
cv::Mat step_edges(const cv::Mat& m, float least, double ratio, bool above_noise) {
  const cv::Mat g1 = gradient_at(m, 1.0), g3 = gradient_at(m, 3.0);
  if (above_noise) {
    std::vector<float> all(g1.begin<float>(), g1.end<float>());
    const auto mid = all.begin() + static_cast<std::ptrdiff_t>(all.size() / 2);
    std::nth_element(all.begin(), mid, all.end());
    least = std::max(least, 3 * *mid);
  }
  cv::Mat steep = g1 >= least, sharp;
  cv::Mat scaled = g3 * ratio;
  cv::compare(g1, scaled, sharp, cv::CMP_GE);
  return steep & sharp;
}

/// The regions the step edges enclose (gaps of a pixel or two bridged),
/// touching this component's cells and unlike the table on the whole: what
/// a shadow's soft edge leaves open is not enclosed.
cv::Mat enclosed_regions(const cv::Mat& m, const cv::Mat& edges, const cv::Mat& own, float low, bool one_sign,
                         const DimObjectParams& p) {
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
    cv::Mat grown;
    cv::dilate(region, grown, k5);
    // A loop of the table's own texture, or of noise. A faint object is
    // brighter or darker all over than the table right around it
    // (`one_sign`), where noise is both; steel is both too, but far from
    // the table in either.
    if (one_sign) {
      cv::Mat ring;
      cv::dilate(grown, ring, k5);
      ring &= ~grown;
      if (std::abs(cv::mean(m, region)[0] - cv::mean(m, ring)[0]) < low) continue;
    } else if (cv::mean(cv::abs(m), region)[0] < low) {
      continue;
    }
    out |= region | (grown & walls);
  }
  return out;
}

/// The objects the step edges enclose around each component of `cells`
/// (CV_8U, coarse grid): unlike the table by `low` on the whole.
/// `brightness_in(roi)`: the brightness of every pixel of roi relative to the table.
std::vector<DimObject> objects_in_cells(const cv::Mat& bgr, const std::function<cv::Mat(const cv::Rect&)>& brightness_in, int f,
                                        const cv::Mat& cells, float low, bool one_sign, const DimObjectParams& p) {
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
    const cv::Mat m = brightness_in(roi);
    const cv::Mat edges = step_edges(m, low / 4, p.sharp_ratio, one_sign);
    // This component's cells at full resolution.
    // (The cells cover the image only to a multiple of f: pixels past them belong to no cell.)
    cv::Mat own = cv::Mat::zeros(roi.size(), CV_8U);
    for (int cy = roi.y / f; cy * f < roi.y + roi.height && cy < labels.rows; ++cy)
      for (int cx = roi.x / f; cx * f < roi.x + roi.width && cx < labels.cols; ++cx)
        if (labels.at<int>(cy, cx) == i) own(cv::Rect(cx * f - roi.x, cy * f - roi.y, f, f) & cv::Rect(0, 0, roi.width, roi.height)).setTo(255);
    cv::Mat mask = enclosed_regions(m, edges, own, low, one_sign, p);
    if (cv::countNonZero(mask) < p.min_area_px) continue;
    const float mean = static_cast<float>(cv::mean(m, mask)[0]);
    out.push_back({roi, std::move(mask), mean});
  }
  return out;
}

/// The table around each cell of `means` (a CV_8UC3 image of cell
/// means), as 1 / colour per channel (CV_32FC3, one per cell): the fitted
/// `table` corrected by the median of its residuals over a window `window`
/// cells wide, the `known` cells (objects found) counting as no residual,
/// so that a window over a pile still sees table. The fitted field misses
/// a light's hot spot by a few per cent, more than a faint object's
/// contrast; the window's median follows it, and an object less than half
/// the window's area does not move it.
cv::Mat local_table(const cv::Mat& means, const TableModel& table, const cv::Mat& known, int window) {
  constexpr float kLevel = 0.002f;  // residual per level of the 8-bit image medianBlur takes (+-25 %)
  // The fitted field at each cell, interpolated between its own cells'
  // centres (it is kept constant over 4 x 4 cells, which under strong
  // uneven light is a step of several per cent).
  cv::Mat fitted;
  cv::resize(table.inv, fitted, cv::Size(table.inv.cols * TableModel::kStep, table.inv.rows * TableModel::kStep), 0, 0, cv::INTER_LINEAR);
  cv::Mat residual(means.size(), CV_8UC3), median;
  for (int y = 0; y < means.rows; ++y)
    for (int x = 0; x < means.cols; ++x) {
      const float* t = fitted.ptr<float>(std::min(y, fitted.rows - 1)) + 3 * std::min(x, fitted.cols - 1);
      const std::uint8_t* px = means.ptr<std::uint8_t>(y) + 3 * x;
      std::uint8_t* r = residual.ptr<std::uint8_t>(y) + 3 * x;
      for (int c = 0; c < 3; ++c)
        r[c] = known.at<std::uint8_t>(y, x) ? 128 : cv::saturate_cast<std::uint8_t>(128.f + (px[c] * t[c] - 1.f) / kLevel);
    }
  // The median over the window, as a 5 x 5 median of the means of
  // window/5 x window/5 cells: a median that wide costs more than all
  // the rest of the stage.
  const int block = std::max(1, window / 5);
  cv::Mat blocks;
  cv::resize(residual, blocks, cv::Size(std::max(1, residual.cols / block), std::max(1, residual.rows / block)), 0, 0, cv::INTER_AREA);
  cv::medianBlur(blocks, blocks, 5);
  cv::resize(blocks, median, residual.size(), 0, 0, cv::INTER_LINEAR);
  cv::Mat inv(means.size(), CV_32FC3);
  for (int y = 0; y < means.rows; ++y)
    for (int x = 0; x < means.cols; ++x) {
      const float* t = fitted.ptr<float>(std::min(y, fitted.rows - 1)) + 3 * std::min(x, fitted.cols - 1);
      const std::uint8_t* r = median.ptr<std::uint8_t>(y) + 3 * x;
      float* out = inv.ptr<float>(y) + 3 * x;
      for (int c = 0; c < 3; ++c) out[c] = t[c] / (1.f + (static_cast<float>(r[c]) - 128.f) * kLevel);
    }
  return inv;
}

/// Brightness of every pixel of `roi` relative to `inv` (one 1 / colour
/// per cell of f px), interpolated between the cells' centres: a field
/// constant per cell would step by a per cent at the cells' edges where
/// the light changes fast, and those steps are edges to the step test.
cv::Mat brightness_between_cells(const cv::Mat& bgr, const cv::Mat& inv, int f, const cv::Rect& roi) {
  cv::Mat m(roi.size(), CV_32F);
  const auto cell = [&](float c, int n) { return std::clamp(c, 0.f, static_cast<float>(n - 1)); };
  for (int y = 0; y < roi.height; ++y) {
    const float fy = cell((static_cast<float>(roi.y + y) + 0.5f) / static_cast<float>(f) - 0.5f, inv.rows);
    const int y0 = static_cast<int>(fy), y1 = std::min(y0 + 1, inv.rows - 1);
    const float wy = fy - static_cast<float>(y0);
    const std::uint8_t* px = bgr.ptr<std::uint8_t>(roi.y + y) + 3 * roi.x;
    float* out = m.ptr<float>(y);
    for (int x = 0; x < roi.width; ++x) {
      const float fx = cell((static_cast<float>(roi.x + x) + 0.5f) / static_cast<float>(f) - 0.5f, inv.cols);
      const int x0 = static_cast<int>(fx), x1 = std::min(x0 + 1, inv.cols - 1);
      const float wx = fx - static_cast<float>(x0);
      float here[3];
      for (int c = 0; c < 3; ++c)
        here[c] = (1 - wy) * ((1 - wx) * inv.ptr<float>(y0)[3 * x0 + c] + wx * inv.ptr<float>(y0)[3 * x1 + c]) +
                  wy * ((1 - wx) * inv.ptr<float>(y1)[3 * x0 + c] + wx * inv.ptr<float>(y1)[3 * x1 + c]);
      out[x] = brightness(px + 3 * x, here);
    }
  }
  return m;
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
  const float low = dim_low(table);
  const cv::Mat cells = dim_cells(coarse, table, detected, region_cells, low, static_cast<float>(p.dark_threshold));
  return objects_in_cells(bgr, [&](const cv::Rect& roi) { return brightness_field(bgr, table, f, roi); }, f, cells, low, false, p);
}

std::vector<DimObject> find_faint_objects(const cv::Mat& bgr, const cv::Mat& coarse, const TableModel& table, int f,
                                          const cv::Mat& detected, const cv::Mat& region_cells, const DimObjectParams& p) {
  // Each cell's mean colour: averaged over its f x f pixels, the sensor
  // noise drops f times.
  cv::Mat means = bgr(cv::Rect(0, 0, coarse.cols * f, coarse.rows * f));
  // Halving at a time takes OpenCV's fast path for a factor of 2 (one
  // step of 8 takes the general one, several times slower).
  int left = f;
  while (left % 2 == 0 && left > 1) {
    cv::resize(means, means, cv::Size(means.cols / 2, means.rows / 2), 0, 0, cv::INTER_AREA);
    left /= 2;
  }
  if (means.size() != coarse.size()) cv::resize(means, means, coarse.size(), 0, 0, cv::INTER_AREA);
  cv::Mat known;  // what is found already, grown by a cell (its own rim is not a faint object)
  cv::dilate(detected, known, cv::Mat());
  const cv::Mat local = local_table(means, table, known, p.faint_window_cells);
  cv::Mat m(coarse.size(), CV_32F);
  std::vector<float> table_m;  // |m| of the table's cells
  table_m.reserve(m.total());
  const auto on_table = [&](int x, int y) {
    return !known.at<std::uint8_t>(y, x) && (region_cells.empty() || region_cells.at<std::uint8_t>(y, x));
  };
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      m.at<float>(y, x) = brightness(means.ptr<std::uint8_t>(y) + 3 * x, local.ptr<float>(y) + 3 * x);
      if (on_table(x, y)) table_m.push_back(std::abs(m.at<float>(y, x)));
    }
  if (table_m.size() < 16) return {};
  // The table's own variation between cells (texture, what the window's
  // median misses), as a robust sigma: its median absolute value / 0.6745.
  const auto mid = table_m.begin() + static_cast<std::ptrdiff_t>(table_m.size() / 2);
  std::nth_element(table_m.begin(), mid, table_m.end());
  const float low = std::max(p.faint_floor, static_cast<float>(p.faint_sigmas) * *mid / 0.6745f);
  cv::Mat cells = cv::Mat::zeros(coarse.size(), CV_8U);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      if (on_table(x, y) && std::abs(m.at<float>(y, x)) > low) cells.at<std::uint8_t>(y, x) = 255;
  // An object longer than the window shows only along its rim, in pieces:
  // joined across four cells, their region of interest holds it whole.
  cv::dilate(cells, cells, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(9, 9)));
  std::vector<DimObject> out =
      objects_in_cells(bgr, [&](const cv::Rect& roi) { return brightness_between_cells(bgr, local, f, roi); }, f, cells, low, true, p);
  // A region the colour test would see is part of an object it found,
  // reached past its cells at full resolution (a wrench's ring), not faint.
  std::erase_if(out, [&](const DimObject& d) { return std::abs(d.brightness) >= p.faint_ceiling; });
  for (DimObject& d : out) d.brightness = mean_brightness(bgr, table, f, d.roi, d.mask);  // as the other stages see it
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
