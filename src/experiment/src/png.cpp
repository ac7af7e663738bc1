#include "graspack/experiment/png.hpp"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

namespace graspack::experiment {

std::string encode_png(const cv::Mat& img) {
  std::vector<std::uint8_t> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("PNG encoding failed");
  return {buf.begin(), buf.end()};
}

}  // namespace graspack::experiment
