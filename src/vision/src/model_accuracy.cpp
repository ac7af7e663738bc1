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
  for (std::size_t i = 0; i < m.contour.size(); i += step) {
    const Eigen::Vector2d p = cam.pixel_to_table({m.contour[i].x, m.contour[i].y});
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
