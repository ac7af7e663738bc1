#pragma once
// PNG bytes of the pictures the commands draw, queued with a command's other
// outputs (io::OutputSet) so that they are written together.
#include <opencv2/core/mat.hpp>
#include <string>

namespace graspack::experiment {

/// The PNG bytes of `img` (8-bit BGR or grey); throws on failure.
std::string encode_png(const cv::Mat& img);

}  // namespace graspack::experiment
