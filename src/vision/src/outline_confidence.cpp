#include "outline_confidence.hpp"

#include <algorithm>
#include <cmath>

namespace graspack::vision::detail {
namespace {

/// The colour at p relative to the table, or false off the image.
bool relative_at(const cv::Mat& bgr, const TableModel& table, int f, cv::Point p, float q[3]) {
  if (p.x < 0 || p.y < 0 || p.x >= bgr.cols || p.y >= bgr.rows) return false;
  const std::uint8_t* px = bgr.ptr<std::uint8_t>(p.y) + 3 * p.x;
  const float* inv = table.at(p.x / f, p.y / f);
  for (int k = 0; k < 3; ++k) q[k] = px[k] * inv[k];
  return true;
}

}  // namespace

double outline_confidence(const std::vector<cv::Point>& contour, const cv::Mat& bgr, const TableModel& table, int f) {
  const std::size_t n = contour.size();
  if (n < 8) return 0;
  const float step = std::max(0.04f, 4 * static_cast<float>(table.sigma_m_coarse));
  int edges = 0, samples = 0;
  for (std::size_t i = 0; i < n; i += 2) {
    const cv::Point t = contour[(i + 3) % n] - contour[(i + n - 3) % n];
    const double len = std::hypot(t.x, t.y);
    if (len == 0) continue;
    // The change across the outline along its normal, within 1.5 px and within 4 px of it.
    const auto side = [&](double d) {
      return cv::Point(static_cast<int>(std::lround(contour[i].x + d * t.y / len)), static_cast<int>(std::lround(contour[i].y - d * t.x / len)));
    };
    float a[3], b[3], c[3], e[3];
    if (!relative_at(bgr, table, f, side(1.5), a) || !relative_at(bgr, table, f, side(-1.5), b) ||
        !relative_at(bgr, table, f, side(4), c) || !relative_at(bgr, table, f, side(-4), e))
      continue;
    ++samples;
    float near = 0, far = 0;
    for (int k = 0; k < 3; ++k) near = std::max(near, std::abs(a[k] - b[k])), far = std::max(far, std::abs(c[k] - e[k]));
    edges += near >= step && near >= 0.5f * far;  // a step, not a ramp
  }
  return samples ? static_cast<double>(edges) / samples : 0;
}

}  // namespace graspack::vision::detail
