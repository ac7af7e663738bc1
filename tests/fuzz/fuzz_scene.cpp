// Scene specs (JSON, graspack render --scene): parsing builds every object's
// shape and checks it lies in view (rendering is left out: milliseconds per input).
#include "fuzz_common.hpp"
#include "graspack/vision/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspack;
  return fuzz::accept_user_errors(
      [&] { (void)vision::parse_scene_json(fuzz::text_of(data, size), "scene.json"); });
}
