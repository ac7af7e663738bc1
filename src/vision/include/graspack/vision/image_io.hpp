#pragma once
// Reading photos and masks from files (and PNG bytes of the pictures the
// commands draw, queued with a command's other outputs in an io::OutputSet),
// guarded like every other input: the
// size in the header is checked before anything is decoded (a 20000 x 20000
// claim is refused at once, not after a gigabyte), and what the codec says
// about a damaged file becomes the one-line error instead of a second line
// on stderr.
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "graspack/vision/camera.hpp"

namespace graspack::vision {

struct ImageHeader {
  std::string format;  ///< "PNG", "JPEG", "BMP", "TIFF"
  int width = 0, height = 0;
};

/// The format and size an image file's first bytes declare; nullopt when the
/// bytes are no PNG, JPEG, BMP or TIFF header.
[[nodiscard]] std::optional<ImageHeader> image_header(std::string_view bytes);

/// Throws std::invalid_argument "WHAT is W x H px; ..." when a side is outside
/// kMinImageSide..kMaxImageSide.
void check_image_size(int width, int height, const std::string& what);

enum class ImageMode { colour, unchanged };

/// The image in `path`, decoded (colour: 8-bit BGR; unchanged: as stored).
/// Throws io::InputError naming the path when it cannot be read, is no
/// image of a known format, declares a size outside the limits, or is
/// damaged or truncated.
[[nodiscard]] cv::Mat read_image(const std::string& path, ImageMode mode);
/// The same for an image's bytes already in memory; `name` is used in errors.
[[nodiscard]] cv::Mat decode_image(std::string_view bytes, const std::string& name, ImageMode mode);

/// The PNG bytes of `img` (8-bit BGR or grey); throws on failure.
[[nodiscard]] std::string encode_png(const cv::Mat& img);

}  // namespace graspack::vision
