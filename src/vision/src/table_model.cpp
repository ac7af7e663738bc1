#include "table_model.hpp"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace graspack::vision::detail {
namespace {

Eigen::Matrix<double, 6, 1> basis(double u, double v) {
  Eigen::Matrix<double, 6, 1> b;
  b << 1, u, v, u * u, u * v, v * v;
  return b;
}

struct Sample {
  Eigen::Matrix<double, 6, 1> b;
  Eigen::Vector3d c;
  bool inlier = true;
};

/// The cells the field is fitted to: the image's border ring, or the
/// table region's own ring (its cells within `ring` of its edge), every
/// second cell.
std::vector<Sample> table_samples(const cv::Mat& coarse, int factor, int W, int H, const cv::Mat& region_cells) {
  std::vector<Sample> samples;
  const int cw = coarse.cols, ch = coarse.rows, ring = 2;
  const auto take = [&](int x, int y) {
    const double xf = x * factor + factor / 2, yf = y * factor + factor / 2;
    const cv::Vec3b p = coarse.at<cv::Vec3b>(y, x);
    samples.push_back({basis((xf - W / 2.0) / W, (yf - H / 2.0) / W), Eigen::Vector3d(p[0], p[1], p[2]), true});
  };
  if (region_cells.empty()) {  // about 550 samples
    for (int y = 0; y < ch; ++y) {
      const bool full_row = y < ring || y >= ch - ring;
      for (int x = 0; x < cw; ++x) {
        if (!full_row && x == ring) x = cw - ring;  // skip the interior
        if ((x + y) & 1) continue;
        take(x, y);
      }
    }
    return samples;
  }
  cv::Mat inner;
  cv::erode(region_cells, inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * ring + 1, 2 * ring + 1)), cv::Point(-1, -1), 1,
            cv::BORDER_CONSTANT, cv::Scalar(0));
  for (int y = 0; y < ch; ++y)
    for (int x = 0; x < cw; ++x)
      if (region_cells.at<std::uint8_t>(y, x) && !inner.at<std::uint8_t>(y, x) && !((x + y) & 1)) take(x, y);
  return samples;
}

}  // namespace

TableModel fit_table(const cv::Mat& coarse, int factor, int W, int H, const cv::Mat& region_cells) {
  std::vector<Sample> samples = table_samples(coarse, factor, W, H, region_cells);
  const int cw = coarse.cols, ch = coarse.rows;
  Eigen::Matrix<double, 6, 3> beta = Eigen::Matrix<double, 6, 3>::Zero();
  std::vector<double> rel(samples.size());
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 3> B = Eigen::Matrix<double, 6, 3>::Zero();
    for (const Sample& s : samples)
      if (s.inlier) {
        A += s.b * s.b.transpose();
        B += s.b * s.c.transpose();
      }
    beta = A.ldlt().solve(B);
    // Objects touching the border are outliers: drop samples far from the fit.
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Eigen::Vector3d f = (samples[i].b.transpose() * beta).transpose();
      rel[i] = ((samples[i].c - f).array() / f.array().max(1.0)).abs().maxCoeff();
    }
    std::vector<double> sorted = rel;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double cut = std::max(0.04, 4 * sorted[sorted.size() / 2]);
    for (std::size_t i = 0; i < samples.size(); ++i) samples[i].inlier = rel[i] <= cut;
  }
  TableModel t;
  const int step = TableModel::kStep;
  t.inv.create((ch + step - 1) / step, (cw + step - 1) / step, CV_32FC3);
  for (int gy = 0; gy < t.inv.rows; ++gy)
    for (int gx = 0; gx < t.inv.cols; ++gx) {
      // The field at the middle of the coarse cells it stands for.
      const double xf = (gx * step + (step - 1) / 2.0) * factor + factor / 2, yf = (gy * step + (step - 1) / 2.0) * factor + factor / 2;
      const Eigen::Vector3d fv = (basis((xf - W / 2.0) / W, (yf - H / 2.0) / W).transpose() * beta).transpose();
      for (int c = 0; c < 3; ++c) t.inv.ptr<float>(gy)[3 * gx + c] = static_cast<float>(1.0 / std::max(fv[c], 1.0));
    }
  double se = 0, sm = 0;
  int n = 0;
  for (const Sample& s : samples) {
    if (!s.inlier) continue;
    const Eigen::Vector3d f = (s.b.transpose() * beta).transpose();
    const Eigen::Vector3d d = s.c.array() / f.array().max(1.0) - 1.0;
    const double m = d.mean();
    se += (d.array() - m).square().sum();
    sm += m * m;
    ++n;
  }
  t.sigma_e_coarse = std::sqrt(se / std::max(n, 1));
  t.sigma_m_coarse = std::sqrt(sm / std::max(n, 1));
  return t;
}

}  // namespace graspack::vision::detail
