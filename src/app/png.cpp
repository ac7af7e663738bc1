#include "png.hpp"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

#include "graspack/io/atomic_file.hpp"

namespace graspack::app {

void write_png(const std::string& path, const cv::Mat& img) {
  std::vector<std::uint8_t> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("PNG encoding failed for " + path);
  io::AtomicFile f(path);
  f.stream().write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
  f.commit();
}

}  // namespace graspack::app
