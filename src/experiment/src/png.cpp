#include "graspack/experiment/png.hpp"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

#include "graspack/io/atomic_file.hpp"

namespace graspack::experiment {

std::string encode_png(const cv::Mat& img) {
  std::vector<std::uint8_t> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("PNG encoding failed");
  return {buf.begin(), buf.end()};
}

void write_png(const std::string& path, const cv::Mat& img, io::Overwrite overwrite) {
  io::write_file_atomically(path, encode_png(img), overwrite);
}

}  // namespace graspack::experiment
