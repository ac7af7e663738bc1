#pragma once
// A model's confidence (ObjectModel::confidence): the share of its outline
// that the image shows as a step edge. At each outline point (every second
// pixel) the colours 1.5 px inside and outside, relative to the table, must
// differ in some channel by at least 4 sigma of the table's own brightness
// variation (and 4 %), and by at least half as much as the colours 4 px
// inside and outside: a step the optics blur by a pixel, not a ramp. An
// object's outline is such a step all round; an outline that runs through a
// shadow's penumbra, along a neighbour of the same colour, or through noise
// is not, there.
#include <opencv2/core/mat.hpp>

#include <vector>

#include "table_model.hpp"

namespace graspack::vision::detail {

double outline_confidence(const std::vector<cv::Point>& contour, const cv::Mat& bgr, const TableModel& table, int f);

}  // namespace graspack::vision::detail
