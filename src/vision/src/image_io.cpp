#include "graspack/vision/image_io.hpp"

#include <fmt/format.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

#include "graspack/io/error.hpp"
#include "graspack/io/read.hpp"

namespace graspack::vision {
namespace {

std::uint32_t be(std::string_view b, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = v << 8 | static_cast<std::uint8_t>(b[at + static_cast<std::size_t>(i)]);
  return v;
}
std::uint32_t le(std::string_view b, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes; i-- > 0;) v = v << 8 | static_cast<std::uint8_t>(b[at + static_cast<std::size_t>(i)]);
  return v;
}

int clamp_side(std::uint64_t v) { return static_cast<int>(std::min<std::uint64_t>(v, 1u << 30)); }

std::optional<ImageHeader> png_header(std::string_view b) {
  if (b.size() < 24 || b.substr(12, 4) != "IHDR") return std::nullopt;
  return ImageHeader{"PNG", clamp_side(be(b, 16, 4)), clamp_side(be(b, 20, 4))};
}

// Walks the JPEG markers to the first start-of-frame (SOF0..SOF15 but the
// tables DHT, JPG and DAC).
std::optional<ImageHeader> jpeg_header(std::string_view b) {
  std::size_t at = 2;
  while (at + 4 <= b.size()) {
    if (static_cast<std::uint8_t>(b[at]) != 0xFF) return std::nullopt;
    const std::uint8_t m = static_cast<std::uint8_t>(b[at + 1]);
    if (m == 0xFF) {
      ++at;  // fill byte
      continue;
    }
    if (m == 0x01 || (m >= 0xD0 && m <= 0xD7)) {
      at += 2;  // markers without a length
      continue;
    }
    const std::uint32_t len = be(b, at + 2, 2);
    if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
      if (at + 9 > b.size()) return std::nullopt;
      return ImageHeader{"JPEG", clamp_side(be(b, at + 7, 2)), clamp_side(be(b, at + 5, 2))};
    }
    if (len < 2) return std::nullopt;
    at += 2 + len;
  }
  return std::nullopt;
}

std::optional<ImageHeader> bmp_header(std::string_view b) {
  if (b.size() < 26) return std::nullopt;
  const auto h = static_cast<std::int32_t>(le(b, 22, 4));
  return ImageHeader{"BMP", clamp_side(le(b, 18, 4)), clamp_side(h < 0 ? -static_cast<std::int64_t>(h) : h)};
}

// The first image file directory's ImageWidth (256) and ImageLength (257).
std::optional<ImageHeader> tiff_header(std::string_view b) {
  const bool little = b[0] == 'I';
  const auto get = [&](std::size_t at, int bytes) { return little ? le(b, at, bytes) : be(b, at, bytes); };
  const std::size_t ifd = get(4, 4);
  if (ifd + 2 > b.size()) return std::nullopt;
  const std::uint32_t n = get(ifd, 2);
  ImageHeader h{"TIFF", 0, 0};
  for (std::uint32_t i = 0; i < n && ifd + 2 + 12 * (i + 1) <= b.size(); ++i) {
    const std::size_t e = ifd + 2 + 12 * i;
    const std::uint32_t tag = get(e, 2), type = get(e + 2, 2);
    const std::uint32_t value = type == 3 ? get(e + 8, 2) : get(e + 8, 4);
    if (tag == 256) h.width = clamp_side(value);
    if (tag == 257) h.height = clamp_side(value);
  }
  if (h.width == 0 || h.height == 0) return std::nullopt;
  return h;
}

// What a codec prints on stderr while it decodes (libpng's "Read Error",
// libjpeg's "Premature end of JPEG file") is caught in a memory file and
// returned, so the caller can say it in its one line. stderr is the process's:
// decodes take turns.
class CodecMessages {
 public:
  CodecMessages() : lock_(mutex()) {
    std::fflush(stderr);
    memfd_ = ::memfd_create("graspack-codec", MFD_CLOEXEC);
    saved_ = memfd_ >= 0 ? ::dup(STDERR_FILENO) : -1;
    if (saved_ >= 0) ::dup2(memfd_, STDERR_FILENO);
  }
  CodecMessages(const CodecMessages&) = delete;
  CodecMessages& operator=(const CodecMessages&) = delete;
  ~CodecMessages() { restore(); }

  /// The first line the codec printed ("" when none).
  std::string first_line() {
    restore();
    if (memfd_ < 0) return "";
    char buf[512];
    const ssize_t n = ::pread(memfd_, buf, sizeof buf, 0);
    std::string text(buf, static_cast<std::size_t>(n > 0 ? n : 0));
    text = text.substr(0, text.find('\n'));
    for (char& c : text)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    return text;
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  std::lock_guard<std::mutex> lock_;
  int memfd_ = -1, saved_ = -1;
};

}  // namespace

std::optional<ImageHeader> image_header(std::string_view b) {
  if (b.size() >= 8 && b.substr(0, 8) == "\x89PNG\r\n\x1a\n") return png_header(b);
  if (b.size() >= 4 && static_cast<std::uint8_t>(b[0]) == 0xFF && static_cast<std::uint8_t>(b[1]) == 0xD8) return jpeg_header(b);
  if (b.size() >= 2 && b.substr(0, 2) == "BM") return bmp_header(b);
  if (b.size() >= 8 && (b.substr(0, 4) == std::string_view("II*\0", 4) || b.substr(0, 4) == std::string_view("MM\0*", 4)))
    return tiff_header(b);
  return std::nullopt;
}

void check_image_size(int width, int height, const std::string& what) {
  if (width < kMinImageSide || height < kMinImageSide || width > kMaxImageSide || height > kMaxImageSide)
    throw std::invalid_argument(fmt::format("{} is {} x {} px; images must be {}..{} px on each side", what, width, height,
                                            kMinImageSide, kMaxImageSide));
}

cv::Mat read_image(const std::string& path, ImageMode mode) {
  // A 8192 x 8192 photo is at most this large even uncompressed (4 channels of 16 bits).
  return decode_image(io::read_input(path, io::ReadLimits{std::size_t{512} << 20, false}), path, mode);
}

cv::Mat decode_image(std::string_view bytes, const std::string& path, ImageMode mode) {
  const auto header = image_header(bytes);
  if (!header) throw io::InputError(path, 0, "not a PNG, JPEG, BMP or TIFF image");
  try {
    check_image_size(header->width, header->height, fmt::format("the {} image", header->format));
  } catch (const std::invalid_argument& e) {
    throw io::InputError(path, 0, e.what());
  }
  const std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
  cv::Mat img;
  std::string said;
  {
    CodecMessages codec;
    try {
      img = cv::imdecode(data, mode == ImageMode::colour ? cv::IMREAD_COLOR : cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      img.release();
    }
    said = codec.first_line();
  }
  if (img.empty() || !said.empty())
    throw io::InputError(path, 0, fmt::format("a damaged or truncated {} image{}", header->format,
                                              said.empty() ? std::string() : " (" + said.substr(0, 120) + ")"));
  // (A JPEG's EXIF orientation may turn it: the sides swap.)
  const bool as_declared = (img.cols == header->width && img.rows == header->height) ||
                           (img.cols == header->height && img.rows == header->width);
  if (!as_declared)
    throw io::InputError(path, 0, fmt::format("a damaged {} image: {} x {} px decoded, {} x {} declared", header->format,
                                              img.cols, img.rows, header->width, header->height));
  return img;
}

std::string encode_png(const cv::Mat& img) {
  std::vector<std::uint8_t> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("PNG encoding failed");
  return {buf.begin(), buf.end()};
}

}  // namespace graspack::vision
