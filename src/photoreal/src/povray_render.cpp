// POV-Ray as graspack's photoreal engine: the render cache, the child
// process, and the camera's lens and sensor applied to what POV-Ray draws.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <system_error>

#include "canvas.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/process.hpp"
#include "graspack/photoreal/photoreal.hpp"
#include "graspack/vision/image_io.hpp"

namespace graspack::photoreal {
namespace fs = std::filesystem;
namespace {

/// POV-Ray's options, part of the cache key: anti-aliasing without jitter
/// (deterministic), one thread, 8-bit PNG, no display, quiet.
std::vector<std::string> povray_options(const Canvas& c) {
  return {"-D", "-V", "-J", "+A0.05", "+AM2", "+R2", "+WT1", "+FN8", fmt::format("+W{}", c.width),
          fmt::format("+H{}", c.height)};
}

std::string hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The last non-empty line POV-Ray wrote to its fatal stream.
std::string fatal_line(const fs::path& p) {
  std::istringstream in(read_all(p));
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last.empty() ? "no message" : last;
}

/// Renders into the cache: POV-Ray writes only below its working directory
/// (its I/O security), so it runs in a fresh folder inside the cache. Its
/// PNG carries the render's date: the pixels are encoded again without it,
/// so a render's file is the same bytes every time, and renamed into place
/// (a reader never sees half a file).
void render_into(const vision::Scene& scene, const fs::path& target, const std::string& cache_dir) {
  static std::atomic<unsigned> counter{0};
  const fs::path work = fs::path(cache_dir) / fmt::format(".render-{}-{}-{}", target.stem().string(), ::getpid(), counter++);
  std::error_code ec;
  fs::create_directories(work, ec);
  if (ec) throw io::InputError(cache_dir, 0, fmt::format("cannot create a render folder in the cache: {}", ec.message()));
  {
    std::ofstream out(work / "scene.pov");
    out << pov_source(scene);
  }
  std::vector<std::string> argv = {"povray", "+Iscene.pov", "+Oscene.png", "+GFfatal.txt"};
  const std::vector<std::string> opts = povray_options(canvas_of(scene.camera));
  argv.insert(argv.end(), opts.begin(), opts.end());
  const int rc = io::run_program(argv, true, work.string());
  const bool made = rc == 0 && fs::is_regular_file(work / "scene.png");
  std::string why = made ? "" : fmt::format("POV-Ray failed (exit {}): {}", rc, fatal_line(work / "fatal.txt"));
  if (made) {
    const std::string png = vision::encode_png(vision::read_image((work / "scene.png").string(), vision::ImageMode::colour));
    std::ofstream((work / "plain.png"), std::ios::binary) << png;
    fs::rename(work / "plain.png", target, ec);
  }
  if (made && ec) why = fmt::format("cannot store the render: {}", ec.message());
  fs::remove_all(work, ec);
  if (!why.empty()) throw io::InputError(target.string(), 0, why);
}

/// The camera's lens (distortion, an off-centre principal point) applied to
/// the pinhole canvas, then blur and sensor noise as the synthetic engine's.
cv::Mat develop(const cv::Mat& canvas_img, const vision::Scene& scene) {
  const vision::Camera& cam = scene.camera;
  const vision::Intrinsics& k = cam.intrinsics();
  const Canvas canvas = canvas_of(cam);
  cv::Mat img;
  canvas_img.convertTo(img, CV_32FC3);
  if (!canvas.identity) {
    cv::Mat mx(k.height, k.width, CV_32F), my(k.height, k.width, CV_32F);
    for (int v = 0; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u) {
        const Eigen::Vector2d n = cam.undistort({(u - k.cx) / k.fx, (v - k.cy) / k.fy});
        mx.at<float>(v, u) = static_cast<float>(canvas.x_of(n.x(), k));
        my.at<float>(v, u) = static_cast<float>(canvas.y_of(n.y(), k));
      }
    cv::Mat out;
    cv::remap(img, out, mx, my, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    img = out;
  }
  const vision::RenderParams& rp = scene.render;
  if (rp.blur > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), rp.blur);
  core::SplitMix64 rng(core::mix_seed(scene.seed, 0x5e7507));
  if (rp.noise > 0)
    for (int y = 0; y < img.rows; ++y) {
      auto* row = img.ptr<cv::Vec3f>(y);
      for (int x = 0; x < img.cols; ++x)
        for (int c = 0; c < 3; ++c) row[x][c] += static_cast<float>(rp.noise * core::standard_normal(rng));
    }
  cv::Mat out;
  img.convertTo(out, CV_8UC3);
  return out;
}

}  // namespace

std::string scene_key(const vision::Scene& scene) {
  std::string all = pov_source(scene);
  for (const std::string& o : povray_options(canvas_of(scene.camera))) all += " " + o;
  return hex(core::fnv1a64(all));
}

std::string default_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "graspack" / "renders").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".cache" / "graspack" / "renders").string();
  return "renders";
}

bool povray_available() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':'))
    if (!d.empty() && ::access((fs::path(d) / "povray").c_str(), X_OK) == 0) return true;
  return false;
}

void check_render(const vision::Scene& scene, const RenderCache& cache) {
  if (scene.render.engine != "povray") return;
  if (cache.dir.empty()) throw io::InputError("render_cache", 0, "the povray engine needs a render cache folder");
  std::error_code ec;
  if (fs::exists(cache.dir, ec) && !fs::is_directory(cache.dir, ec))
    throw io::InputError(cache.dir, 0, "cannot create a render folder in the cache: Not a directory");
  const std::string key = scene_key(scene);
  if (fs::is_regular_file(fs::path(cache.dir) / (key + ".png"))) return;
  if (!cache.may_render) throw io::InputError(cache.dir, 0, fmt::format("render {} is not in the cache, and rendering is off", key));
  if (!povray_available())
    throw io::InputError("povray", 0, fmt::format("POV-Ray is not on PATH (Debian: apt-get install povray); the povray "
                                                  "engine needs it for render {}, which {} does not hold", key, cache.dir));
}

cv::Mat render(const vision::Scene& scene, const RenderCache& cache) {
  if (scene.render.engine != "povray") return vision::render(scene);
  check_render(scene, cache);
  const std::string key = scene_key(scene);
  const fs::path file = fs::path(cache.dir) / (key + ".png");
  if (!fs::is_regular_file(file)) render_into(scene, file, cache.dir);
  const Canvas canvas = canvas_of(scene.camera);
  const cv::Mat drawn = vision::read_image(file.string(), vision::ImageMode::colour);
  if (drawn.cols != canvas.width || drawn.rows != canvas.height)
    throw io::InputError(file.string(), 0, fmt::format("a cached render is {} x {} px where {} x {} were asked", drawn.cols,
                                                       drawn.rows, canvas.width, canvas.height));
  return develop(drawn, scene);
}

}  // namespace graspack::photoreal
