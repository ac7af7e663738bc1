#pragma once
// Pictures like the paper's Figure 2: the object models drawn on the camera
// image they were made from (`graspack render --model`).
#include <opencv2/core/mat.hpp>
#include <vector>

#include "graspack/vision/modeller.hpp"

namespace graspack::vision {

/// Each model's contour pixels (red) and minimum bounding box: light blue,
/// the top object's (the first model, which a tidy-up grasps) green and
/// drawn last, over the others.
void draw_models(cv::Mat& bgr, const std::vector<ObjectModel>& models);

}  // namespace graspack::vision
