#include "side_faces.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace graspack::vision::detail {

float widest_inside(const cv::Mat& piece) {
  cv::Mat dist;
  cv::distanceTransform(piece, dist, cv::DIST_L2, 3);
  double widest = 0;
  cv::minMaxLoc(dist, nullptr, &widest);
  return static_cast<float>(widest);
}

namespace {

constexpr float kGrey = 0.06f;

/// A colour's departure from grey: its chromaticity less (1, 1, 1).
Eigen::Vector3f hue(const Eigen::Vector3f& q) { return q / std::max(q.sum() / 3.f, 1e-3f) - Eigen::Vector3f::Ones(); }

}  // namespace

bool of_the_tops_hue(const PieceLook& strip, const PieceLook& top) {
  const Eigen::Vector3f a = hue(strip.q), b = hue(top.q);
  if (b.norm() < kGrey) return true;
  return a.norm() >= 0.3f * b.norm() && a.dot(b) >= 0.7f * a.norm() * b.norm();
}

bool is_side_face(const PieceLook& side, const PieceLook& top) {
  constexpr float kSameHue = 0.95f;
  if (side.width > kSideWidth || top.width <= kSideWidth) return false;
  const float scale = side.q.sum() / std::max(top.q.sum(), 1e-3f);
  if (scale < 0.25f || scale > 2.f) return false;
  const Eigen::Vector3f a = hue(side.q), b = hue(top.q);
  if (b.norm() < kGrey) return a.norm() < 1.5f * kGrey;
  const float ratio = a.norm() / b.norm();
  return ratio >= 0.3f && ratio <= 1.3f && a.dot(b) >= kSameHue * a.norm() * b.norm();
}

bool join_side_faces(std::vector<cv::Mat>& pieces, const std::vector<PieceLook>& looks, const cv::Mat& limit) {
  bool any = false;
  const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].empty() || looks[i].width > kSideWidth) continue;
    cv::Mat reach;
    cv::dilate(pieces[i], reach, k5);
    for (std::size_t j = 0; j < pieces.size(); ++j) {
      if (j == i || pieces[j].empty() || !is_side_face(looks[i], looks[j])) continue;
      if (cv::countNonZero(reach & pieces[j]) == 0) continue;
      // The seam between them goes back with the strip.
      cv::Mat joined = pieces[i] | pieces[j];
      cv::morphologyEx(joined, joined, cv::MORPH_CLOSE, k5);
      pieces[j] = limit.empty() ? joined : joined & limit;
      pieces[i] = cv::Mat();
      any = true;
      break;
    }
  }
  return any;
}

}  // namespace graspack::vision::detail
