#include "graspack/grasp/draw.hpp"

#include <opencv2/imgproc.hpp>

namespace graspack::grasp {

void draw_box(cv::Mat& image, const vision::Box& b) {
  const cv::RotatedRect rr(cv::Point2f(static_cast<float>(b.cx), static_cast<float>(b.cy)),
                           cv::Size2f(static_cast<float>(b.w), static_cast<float>(b.h)),
                           static_cast<float>(b.angle * 180 / CV_PI));
  cv::Point2f v[4];
  rr.points(v);
  for (int i = 0; i < 4; ++i) cv::line(image, v[i], v[(i + 1) % 4], cv::Scalar(255, 200, 120), 1, cv::LINE_AA);
}

void draw_grasp(cv::Mat& image, const Grasp& g) {
  const auto& a = g.regions_px[0];
  const auto& b = g.regions_px[1];
  cv::line(image, cv::Point2d((a.x0 + a.x1) / 2, (a.y0 + a.y1) / 2), cv::Point2d((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2),
           cv::Scalar(0, 200, 0), 2, cv::LINE_AA);
  cv::line(image, cv::Point2d(a.x0, a.y0), cv::Point2d(a.x1, a.y1), cv::Scalar(0, 0, 255), 3, cv::LINE_AA);
  cv::line(image, cv::Point2d(b.x0, b.y0), cv::Point2d(b.x1, b.y1), cv::Scalar(0, 0, 255), 3, cv::LINE_AA);
}

}  // namespace graspack::grasp
