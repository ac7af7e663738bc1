#include "table_model.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace graspack::vision::detail {
namespace {

Eigen::Matrix<double, 6, 1> basis(double u, double v) {
  Eigen::Matrix<double, 6, 1> b;
  b << 1, u, v, u * u, u * v, v * v;
  return b;
}

}  // namespace

TableModel fit_table(const cv::Mat& coarse, int factor, int W, int H) {
  struct Sample {
    Eigen::Matrix<double, 6, 1> b;
    Eigen::Vector3d c;
    bool inlier = true;
  };
  std::vector<Sample> samples;
  const int cw = coarse.cols, ch = coarse.rows, ring = 2;
  auto coord = [&](int x, int y) {
    const double xf = x * factor + factor / 2, yf = y * factor + factor / 2;
    return basis((xf - W / 2.0) / W, (yf - H / 2.0) / W);
  };
  // The border ring, every second cell: about 550 samples.
  for (int y = 0; y < ch; ++y) {
    const bool full_row = y < ring || y >= ch - ring;
    for (int x = 0; x < cw; ++x) {
      if (!full_row && x == ring) x = cw - ring;  // skip the interior
      if ((x + y) & 1) continue;
      const cv::Vec3b p = coarse.at<cv::Vec3b>(y, x);
      samples.push_back({coord(x, y), Eigen::Vector3d(p[0], p[1], p[2]), true});
    }
  }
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
