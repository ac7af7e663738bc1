#include "graspack/vision/draw.hpp"

#include <opencv2/imgproc.hpp>

namespace graspack::vision {

void draw_models(cv::Mat& bgr, const std::vector<ObjectModel>& models) {
  for (std::size_t k = models.size(); k-- > 0;) {
    const ObjectModel& m = models[k];
    const bool top = k == 0 && !m.occluded;
    for (const cv::Point& p : m.contour) bgr.at<cv::Vec3b>(p) = cv::Vec3b(0, 0, 255);
    const cv::RotatedRect r(cv::Point2f(static_cast<float>(m.box_px.cx), static_cast<float>(m.box_px.cy)),
                            cv::Size2f(static_cast<float>(m.box_px.w), static_cast<float>(m.box_px.h)),
                            static_cast<float>(m.box_px.angle * 180 / CV_PI));
    cv::Point2f v[4];
    r.points(v);
    for (int i = 0; i < 4; ++i)
      cv::line(bgr, v[i], v[(i + 1) % 4], top ? cv::Scalar(60, 220, 60) : cv::Scalar(255, 200, 120), top ? 2 : 1, cv::LINE_AA);
  }
}

}  // namespace graspack::vision
