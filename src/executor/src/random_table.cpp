// Random tables of the paper's household objects, in view of the camera.
#include "graspack/executor/tidy.hpp"

#include <opencv2/core.hpp>
#include <stdexcept>

#include "graspack/core/prng.hpp"

namespace graspack::executor {
namespace {

const std::vector<std::string>& table_objects() {
  static const std::vector<std::string> names = {"remote_control", "music_player", "box", "pepper_shaker", "salt_shaker",
                                                 "rattle", "rectangle", "rounded_rectangle", "ellipse", "l_shape"};
  return names;
}


}  // namespace

vision::Scene random_table(int n, std::uint64_t seed) {
  if (n < 1 || n > 60) throw std::invalid_argument("a table holds 1..60 objects");
  core::SplitMix64 rng(core::mix_seed(seed, 0x7ab1e));
  vision::Scene scene;
  scene.seed = seed;
  for (int i = 0; i < n; ++i) {
    vision::SceneObject o;
    o.spec.name = table_objects()[rng.below(table_objects().size())];
    o.spec.seed = rng.next();
    for (int attempt = 0; attempt < 30; ++attempt) {
      o.x_mm = -210 + 420 * rng.uniform();
      o.y_mm = -155 + 310 * rng.uniform();
      o.theta = 2 * CV_PI * rng.uniform();
      vision::Scene one;
      one.objects = {o};
      try {
        vision::check_scene_in_view(one, "");
        break;
      } catch (const std::exception&) {
        o.x_mm = o.y_mm = 0;
      }
    }
    scene.objects.push_back(o);
  }
  return scene;
}

}  // namespace graspack::executor
