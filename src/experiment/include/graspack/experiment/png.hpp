#pragma once
// PNG output for the pictures the commands draw, written atomically.
#include <opencv2/core/mat.hpp>
#include <string>

#include "graspack/io/atomic_file.hpp"

namespace graspack::experiment {

/// Encodes `img` (8-bit BGR or grey) as PNG and writes it atomically; throws on failure.
void write_png(const std::string& path, const cv::Mat& img, io::Overwrite overwrite);
/// The PNG bytes of `img`, for outputs that are committed together with others.
std::string encode_png(const cv::Mat& img);

}  // namespace graspack::experiment
