#include "graspack/vision/model_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "graspack/vision/scene.hpp"

namespace graspack::vision {

BoxError compare_box(const Box& m, const TruthObject& t) {
  BoxError e;
  e.centre_mm = std::hypot(m.cx - t.box_cx, m.cy - t.box_cy);
  e.width_mm = m.w - t.box_w;
  e.height_mm = m.h - t.box_h;
  if (!t.straight_sides) {
    e.angle_deg = std::nan("");
    return e;
  }
  const bool square = t.box_w - t.box_h < 2.0;
  const double period = square ? CV_PI / 2 : CV_PI;
  double d = std::fmod(std::fabs(m.angle - t.box_angle), period);
  d = std::min(d, period - d);
  e.angle_deg = d * 180 / CV_PI;
  return e;
}

double outline_iou(const ObjectModel& m, const TruthObject& t, const Camera& cam) {
  constexpr double kCell = 0.25;  // mm per raster cell
  std::vector<Eigen::Vector2d> outline;
  const Camera seen = camera_for(m, cam);
  for (const cv::Point& p : m.contour) outline.push_back(seen.pixel_to_table({p.x, p.y}));
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  const auto grow = [&](const Eigen::Vector2d& v) {
    x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y()), x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
  };
  for (const auto& v : outline) grow(v);
  for (const auto& p : t.parts)
    for (const auto& v : p) grow(v);
  if (outline.size() < 3 || !(x1 - x0 < 2000 && y1 - y0 < 2000)) return 0;
  const cv::Size size(static_cast<int>((x1 - x0) / kCell) + 3, static_cast<int>((y1 - y0) / kCell) + 3);
  const auto raster = [&](const std::vector<Eigen::Vector2d>& poly) {
    std::vector<cv::Point> q;
    for (const auto& v : poly) q.emplace_back(static_cast<int>(std::lround((v.x() - x0) / kCell)) + 1,
                                             static_cast<int>(std::lround((v.y() - y0) / kCell)) + 1);
    return q;
  };
  cv::Mat a = cv::Mat::zeros(size, CV_8U), b = cv::Mat::zeros(size, CV_8U);
  cv::fillPoly(a, std::vector<std::vector<cv::Point>>{raster(outline)}, cv::Scalar(255));
  for (const auto& p : t.parts) cv::fillPoly(b, std::vector<std::vector<cv::Point>>{raster(p)}, cv::Scalar(255));
  const int both = cv::countNonZero(a & b), either = cv::countNonZero(a | b);
  return either > 0 ? static_cast<double>(both) / either : 0;
}

double outside_by(const TruthObject& t, double x, double y) {
  double best = 1e18;
  for (const auto& part : t.parts) {
    std::vector<cv::Point2f> c;
    for (const auto& v : part) c.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
    best = std::min(best, -cv::pointPolygonTest(c, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), true));
  }
  return best;
}

int shown_truth(const ObjectModel& m, const std::vector<TruthObject>& truth, const Camera& cam) {
  std::vector<int> votes(truth.size(), 0);
  const std::size_t step = std::max<std::size_t>(1, m.contour.size() / 40);
  const Camera seen = camera_for(m, cam);
  for (std::size_t i = 0; i < m.contour.size(); i += step) {
    const Eigen::Vector2d p = seen.pixel_to_table({m.contour[i].x, m.contour[i].y});
    for (std::size_t k = 0; k < truth.size(); ++k)
      if (outside_by(truth[k], p.x(), p.y()) <= 2.0) ++votes[k];
  }
  int best = -1;
  for (int k = static_cast<int>(truth.size()) - 1; k >= 0; --k)
    if (votes[static_cast<std::size_t>(k)] > 0 && (best < 0 || votes[static_cast<std::size_t>(k)] > votes[static_cast<std::size_t>(best)]))
      best = k;
  return best;
}

}  // namespace graspack::vision
