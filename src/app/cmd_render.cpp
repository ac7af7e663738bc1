// graspack render: a synthetic camera image and its ground truth.
#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "graspack/photoreal/photoreal.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/vision/draw.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"

namespace graspack::app {
namespace {

struct RenderOptions {
  std::string scene;
  std::string out = "scene.png";
  std::string truth;
  std::uint64_t seed = 1;
  bool model = false;
  std::string engine;  ///< overrides the scene's render.engine when given
  std::string render_cache = photoreal::default_cache_dir();
};

int run_render(const RenderOptions& o, io::Overwrite overwrite) {
  const std::string truth = o.truth.empty() ? std::filesystem::path(o.out).replace_extension(".json").string() : o.truth;
  io::check_outputs({{"--out", o.out}, {"--truth", truth}}, overwrite);
  vision::Scene scene = vision::parse_scene(o.scene, o.seed);
  if (!o.engine.empty()) scene.render.engine = o.engine;
  vision::check_scene_in_view(scene, o.scene);
  cv::Mat img = photoreal::render(scene, {o.render_cache, true});
  if (o.model) vision::draw_models(img, vision::model_objects(img, scene.camera, vision::modeller_params_for(scene)));  // like the paper's Figure 2
  // Both files or neither.
  io::OutputSet outputs(overwrite);
  outputs.add(o.out, vision::encode_png(img));
  outputs.add(truth, vision::scene_truth_json(scene));
  outputs.commit();
  fmt::print("{} ({}x{}) and {}\n", o.out, img.cols, img.rows, truth);
  return 0;
}

}  // namespace

Runner add_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  std::string seeded;  // the families after the two polygons, which take width_mm and height_mm
  for (std::size_t i = 2; i < vision::shape_families().size(); ++i) seeded += (i > 2 ? ", " : "") + vision::shape_families()[i];
  app.description(fmt::format(
      "Render a synthetic wrist-camera image of objects on the table, with its exact ground truth (JSON:\n"
      "objects, poses, footprint polygons in mm, minimum boxes, camera).\n"
      "SPEC is a shape name (one object under the camera), inline JSON or a JSON file:\n"
      "  {{\"seed\": 3, \"render\": {{\"noise\": 2, \"shadow\": true}},\n"
      "   \"objects\": [{{\"shape\": \"remote_control\", \"x_mm\": 10, \"y_mm\": -5, \"theta\": 0.4}}]}}\n"
      "Shapes: rattle, salt_shaker, pepper_shaker, remote_control, music_player, box, rectangle,\n"
      "rounded_rectangle, ellipse, l_shape (sizes width_mm, height_mm, radius_mm in (0, 1000] mm; left out: the default); seeded\n"
      "families (seed picks the member): convex_polygon, nonconvex_polygon (width_mm, height_mm), {}\n"
      "(width_mm: the longer side); your own: {{\"shape\": \"polygon\", \"points_mm\":\n"
      "[[x, y], ...], \"holes_mm\": [...]}} or \"file\": \"cup.csv\" (x_mm,y_mm per line) or {{\"shape\":\n"
      "\"mask\", \"mask\": \"cup.png\", \"length_mm\": 80}} (a silhouette image). Render keys: noise (grey levels), blur (px), illumination (0..0.6),\n"
      "table_texture, object_texture, shadow, shadow_strength, shadow_offset_mm, table_colour [b,g,r], engine\n"
      "(synthetic, povray: ray-traced by POV-Ray), table (povray: {}).\n"
      "Object keys for povray: material ({}), thickness_mm (20).\n"
      "Camera keys: height_mm (500), x_mm, y_mm, yaw, tilt (rad, oblique), width, height, fx, fy, cx, cy, k1, k2.",
      seeded, fmt::join(vision::table_finishes(), ", "), fmt::join(vision::material_names(), ", ")));
  app.add_option("--scene", o->scene, "Scene spec: shape name, inline JSON or JSON file")->required();
  app.add_option("--out", o->out, "PNG image to write")->capture_default_str();
  app.add_option("--truth", o->truth, "Ground-truth JSON to write (default: the image path with .json)");
  app.add_option("--engine", o->engine, "Render engine instead of the scene's: synthetic, or povray (a photoreal image by "
                 "POV-Ray, cached)")->check(CLI::IsMember(vision::render_engines()));
  app.add_option("--render-cache", o->render_cache, "Folder of povray renders by scene key (made when missing)")->capture_default_str();
  app.add_option("--seed", o->seed, "Seed when the spec has none")->check(seed_check())->capture_default_str();
  app.add_flag("--model", o->model, "Draw the object modeller's contours (red) and minimum boxes on the image: light blue, the top\n"
               "object's (the first model, which a tidy-up grasps) green");
  return [o](const Context& ctx) { return run_render(*o, ctx.overwrite); };
}

}  // namespace graspack::app
