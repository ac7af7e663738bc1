#pragma once
// The modeller's picture of the bare table (modeller.hpp, stage 1) and the
// per-pixel test "is this table?" that every later stage asks.
#include <opencv2/core/mat.hpp>

#include <algorithm>
#include <cstdint>

namespace graspack::vision::detail {

/// The table's colour as a field: per channel a quadratic in the normalised
/// image coordinates, evaluated once per coarse cell as 1 / F (the field is
/// smooth: within a cell it changes by well under 1 %).
struct TableModel {
  static constexpr int kStep = 4;  ///< coarse cells per field cell
  cv::Mat inv;                     ///< CV_32FC3: 1 / F per channel, one value per kStep x kStep coarse cells
  double sigma_e_coarse = 0, sigma_m_coarse = 0;
  /// 1 / F at coarse cell (x, y).
  [[nodiscard]] const float* at(int x, int y) const {
    return inv.ptr<float>(std::min(y / kStep, inv.rows - 1)) + 3 * std::min(x / kStep, inv.cols - 1);
  }
};

/// Fits the field robustly to the border ring of the coarse cells (every
/// `factor`-th pixel of a W x H image): objects touching the border are
/// outliers. With `region_cells` (CV_8U, the coarse grid's size: the
/// table's cells in a photo whose border shows more than table), to the
/// ring along that region's edge instead.
TableModel fit_table(const cv::Mat& coarse, int factor, int W, int H, const cv::Mat& region_cells = {});

struct Thresholds {
  float inv_e2, inv_dark2, inv_bright2;  // 1 / threshold^2
};

/// Squared object score: >= 1 means "not table". Linear in coverage before squaring.
inline float score2(const std::uint8_t* px, const float* inv, const Thresholds& t, float* dir = nullptr) {
  const float d0 = px[0] * inv[0] - 1.f, d1 = px[1] * inv[1] - 1.f, d2 = px[2] * inv[2] - 1.f;
  const float m = (d0 + d1 + d2) * (1.f / 3.f);
  const float e0 = d0 - m, e1 = d1 - m, e2 = d2 - m;
  const float se = (e0 * e0 + e1 * e1 + e2 * e2) * t.inv_e2;
  const float sm = m * m * (m < 0 ? t.inv_dark2 : t.inv_bright2);
  if (dir) {
    dir[0] = d0;
    dir[1] = d1;
    dir[2] = d2;
  }
  return std::max(se, sm);
}

}  // namespace graspack::vision::detail
