#include "sensor_noise.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace graspack::vision::detail {

namespace {

/// The median of the values counted in `hist`, read between its integer
/// bins as if each bin's values spread over [k - 0.5, k + 0.5).
double median_of(const std::array<int, 256>& hist, int total) {
  int below = 0;
  for (int k = 0; k < 256; ++k) {
    if (2 * (below + hist[k]) >= total) return k - 0.5 + (0.5 * total - below) / std::max(hist[k], 1);
    below += hist[k];
  }
  return 255;
}

}  // namespace

double relative_noise(const cv::Mat& bgr, int f, const cv::Mat& region) {
  // Histograms, not a sort: this runs on every image, and the noise of a
  // clean one must cost next to nothing.
  std::array<int, 256> diff{}, level{};
  int n = 0;
  for (int y = f / 2; y < bgr.rows; y += f) {
    const auto* row = bgr.ptr<std::uint8_t>(y);
    for (int x = f / 2; x + 1 < bgr.cols; x += f) {
      if (!region.empty() && !region.at<std::uint8_t>(y, x)) continue;
      for (int c = 0; c < 3; ++c) {
        ++diff[static_cast<std::size_t>(std::abs(row[3 * x + c] - row[3 * x + 3 + c]))];
        ++level[row[3 * x + c]];
      }
      n += 3;
    }
  }
  if (n == 0) return 0;
  const double mad = std::max(0.0, median_of(diff, n)), brightness = std::max(1.0, median_of(level, n));
  return mad / (0.6745 * std::sqrt(2.0)) / brightness;
}

const cv::Mat& smooth_if_noisy(const cv::Mat& bgr, int f, const cv::Mat& region, cv::Mat& storage) {
  const double noise = relative_noise(bgr, f, region);
  if (noise <= kNoisyAbove) return bgr;
  const double s = std::min(kMaxBlurPx, noise / kNoiseTarget / (2 * std::sqrt(M_PI)));
  cv::GaussianBlur(bgr, storage, cv::Size(0, 0), s, s, cv::BORDER_REPLICATE);
  return storage;
}

}  // namespace graspack::vision::detail
