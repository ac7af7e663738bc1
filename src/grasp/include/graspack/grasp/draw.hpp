#pragma once
// Pictures like the paper's Figure 5: the modelled box (light blue), the two
// grasp regions (red) and the supporting line between them (green), drawn on
// a BGR camera image. One drawing for `graspack grasp --draw` and the
// executor's step pictures.
#include <opencv2/core/mat.hpp>

#include "graspack/grasp/grasp.hpp"
#include "graspack/vision/modeller.hpp"

namespace graspack::grasp {

void draw_box(cv::Mat& image, const vision::Box& box_px);
void draw_grasp(cv::Mat& image, const Grasp& grasp);

}  // namespace graspack::grasp
