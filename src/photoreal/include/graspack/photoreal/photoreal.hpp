#pragma once
// Photoreal scenes: a vision::Scene ray-traced by POV-Ray (Debian's
// `povray`, run as a child process, no shell) instead of graspack's flat
// synthetic renderer. Objects are their exact footprints extruded by their
// thickness, in matte plastic, polished metal, wood or paper, on a grey,
// wood, granite or low-contrast table, under an area light with soft
// shadows, seen by the scene's camera (perspective, oblique when tilted, with
// its radial distortion). The ground truth is vision::ground_truth(scene),
// the same footprints.
//
// POV-Ray draws the noise-free image; the lens distortion, blur and sensor
// noise are added here, seeded by the scene. So a render is cached by the
// hash of what POV-Ray is given (scene_key), and the noise levels of an
// experiment share one render. Renders are deterministic: no jitter, no
// radiosity, one POV-Ray thread each.
#include <opencv2/core/mat.hpp>
#include <string>

#include "graspack/vision/scene.hpp"

namespace graspack::photoreal {

/// Where renders are kept, by scene key. `dir` is created when missing.
/// With `may_render` false a render missing from the cache is an error
/// (tests and CI read committed renders and never start POV-Ray).
struct RenderCache {
  std::string dir;
  bool may_render = true;
};

/// The scene description POV-Ray renders (its SDL): an ideal pinhole camera
/// of `canvas` pixels, wider than the camera's image when its distortion
/// needs the margin.
[[nodiscard]] std::string pov_source(const vision::Scene& scene);
/// The cache key of a scene's render: 16 hex digits of a 64-bit hash of the
/// POV-Ray source and the command's options.
[[nodiscard]] std::string scene_key(const vision::Scene& scene);

/// The scene's image under its engine (scene.render.engine): the synthetic
/// renderer, or the POV-Ray render from the cache (rendered into it first
/// when missing) with distortion, blur and noise applied. 8-bit BGR, the
/// camera's size. Throws io::InputError naming the cache when POV-Ray is
/// missing, fails, or may not run and the render is not cached.
[[nodiscard]] cv::Mat render(const vision::Scene& scene, const RenderCache& cache);

/// Throws what render() would before it starts POV-Ray: the cache is not a
/// folder, or the render is missing and POV-Ray cannot be run. For checking
/// an experiment before any work.
void check_render(const vision::Scene& scene, const RenderCache& cache);

/// The cache a user's renders go to unless told: $XDG_CACHE_HOME/graspack/renders,
/// else ~/.cache/graspack/renders, else renders/ in the working directory.
[[nodiscard]] std::string default_cache_dir();

/// True when `povray` can be started (it is on PATH).
[[nodiscard]] bool povray_available();

}  // namespace graspack::photoreal
