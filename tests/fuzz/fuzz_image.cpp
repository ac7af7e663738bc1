// Photos and masks: any bytes through the header check and the decoder, and
// images of any size, 0 x 0 included, through the modeller. The first two
// bytes pick a size up to 255 x 255 for a synthetic image filled from the
// rest, so the sizes below and around the modeller's minimum are all tried.
#include <opencv2/core.hpp>

#include "fuzz_common.hpp"
#include "graspack/vision/camera.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/vision/modeller.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspack;
  fuzz::accept_user_errors([&] {
    const cv::Mat img = vision::decode_image(fuzz::text_of(data, size), "photo.png", vision::ImageMode::colour);
    vision::Intrinsics k;
    k.width = img.cols;
    k.height = img.rows;
    (void)vision::model_objects(img, vision::Camera::looking_down(500, 0, 0, 0, k));
  });
  if (size < 2) return 0;
  const int w = data[0], h = data[1];
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(90, 160, 90));
  for (std::size_t i = 2; i < size && i - 2 < img.total() * 3; ++i) img.data[i - 2] = data[i];
  return fuzz::accept_user_errors([&] {
    (void)vision::model_objects(img, vision::Camera::looking_down());
  });
}
