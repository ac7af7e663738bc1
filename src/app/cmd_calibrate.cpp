// graspack calibrate: the camera JSON from chessboard photos.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "commands.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/error.hpp"
#include "graspack/vision/calibration.hpp"

namespace graspack::app {
namespace {

struct CalibrateOptions {
  std::string boards, table, inner = "9x6", out = "camera.json";
  double square_mm = 20;
};

/// The photos in a folder (PNG, JPEG, BMP, TIFF), by name.
std::vector<std::string> photos_in(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw io::InputError("--boards", 0, fmt::format("'{}' is not a folder", dir));
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (e.is_regular_file() && (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff"))
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

vision::BoardSpec board_of(const CalibrateOptions& o) {
  // COLSxROWS, each one or two digits.
  const std::size_t x = o.inner.find('x');
  const auto count = [&](std::size_t from, std::size_t to) {
    const std::string d = o.inner.substr(from, to - from);
    if (d.empty() || d.size() > 2 || d.find_first_not_of("0123456789") != std::string::npos)
      throw io::InputError("--inner", 0, fmt::format("'{}': expected COLSxROWS, as 9x6", o.inner));
    return std::stoi(d);
  };
  if (x == std::string::npos) throw io::InputError("--inner", 0, fmt::format("'{}': expected COLSxROWS, as 9x6", o.inner));
  vision::BoardSpec b{count(0, x), count(x + 1, o.inner.size()), o.square_mm};
  if (b.cols < 3 || b.rows < 3 || (b.cols + b.rows) % 2 == 0)
    throw io::InputError("--inner", 0, fmt::format("'{}': at least 3 x 3 inner corners, one count odd and one even (so the "
                                                   "board's corners tell its two ends apart)", o.inner));
  return b;
}

int run_calibrate(const CalibrateOptions& o, io::Overwrite overwrite) {
  io::check_outputs({{"--out", o.out}}, overwrite);
  const vision::BoardSpec board = board_of(o);
  const vision::Calibration c = vision::calibrate(photos_in(o.boards), o.table, board);
  io::OutputSet outputs(overwrite);
  outputs.add(o.out, vision::calibration_json(c));
  outputs.commit();
  const auto& k = c.camera.intrinsics();
  fmt::print("{}: fx {:.1f}, fy {:.1f}, cx {:.1f}, cy {:.1f}, k1 {:.4f}, k2 {:.4f}; camera at ({:.1f}, {:.1f}, {:.1f}) mm; "
             "{} boards, RMS {:.3f} px\n",
             o.out, k.fx, k.fy, k.cx, k.cy, k.k1, k.k2, c.camera.centre().x(), c.camera.centre().y(), c.camera.centre().z(), c.boards,
             c.rms_px);
  return 0;
}

}  // namespace

Runner add_calibrate(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  app.description(
      "Calibrate the camera from chessboard photos (OpenCV calib3d) and write the camera JSON that --camera reads:\n"
      "intrinsics, radial distortion (k1, k2) and the table's pose. --boards holds photos of the board in several\n"
      "poses (at least 3 where it is found); --table is a photo of the board lying on the table, taken from the\n"
      "camera's working pose. The table's frame is that board's: the origin at its first inner corner, beside a\n"
      "black corner square; x along its rows of --inner's first count; z up.\n"
      "Example:\n"
      "  graspack calibrate --boards instances/photo/boards --table instances/photo/table.png --inner 9x6 --square-mm 20 --out camera.json\n"
      "  graspack grasp --image instances/photo/photo.png --camera camera.json --out photo_grasps.csv");
  app.add_option("--boards", o->boards, "Folder of photos of the board in several poses")->required();
  app.add_option("--table", o->table, "Photo of the board lying on the table")->required();
  app.add_option("--inner", o->inner, "Inner corners COLSxROWS (one odd, one even)")->capture_default_str();
  app.add_option("--square-mm", o->square_mm, "Side of a square, mm")->check(finite_in(0.1, 1000))->capture_default_str();
  app.add_option("--out", o->out, "Camera JSON to write")->capture_default_str();
  return [o](const Context& ctx) { return run_calibrate(*o, ctx.overwrite); };
}

}  // namespace graspack::app
