// graspack grasp: the grasp experiment's flags (graspack/experiment/grasp_sweep.hpp runs it).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "graspack/experiment/cells.hpp"
#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/experiment/options.hpp"
#include "graspack/experiment/photo.hpp"
#include "graspack/grasp/grasp_planner.hpp"

namespace graspack::app {

CLI::Validator grasp_planner_check() {
  std::vector<std::string> names;
  for (const auto& p : grasp::grasp_planners()) names.emplace_back(p.name);
  return CLI::IsMember(names);
}

void add_gripper_options(CLI::App& app, packing::Gripper& g) {
  app.add_option("--jaw-length-mm", g.jaw_length_mm, "Jaw length along the object's edge (mm)")->capture_default_str();
  app.add_option("--jaw-mm", g.jaw_thickness_mm, "Jaw thickness, across the closing direction (mm)")->capture_default_str();
  app.add_option("--clearance-mm", g.jaw_clearance_mm, "Room left beside each jaw for positioning error (mm)")
      ->capture_default_str();
  app.add_option("--max-opening-mm", g.max_opening_mm, "Largest distance between the open jaws (mm)")->capture_default_str();
  app.add_option("--friction", g.friction, "Jaw-object Coulomb friction coefficient (0..2)")->capture_default_str();
}

Runner add_grasp(CLI::App& app) {
  auto o = std::make_shared<GraspOptions>();
  auto photo = std::make_shared<PhotoOptions>();
  app.description(
      "Plan parallel-jaw grasps from rendered camera images and check each one against the exact footprints:\n"
      "each trial renders a fresh scene (new seed, pose, noise), models the top object, plans, evaluates.\n"
      "Outcomes: success, collision_on_descent, no_contact, too_wide, not_antipodal, contact_too_short.\n"
      "Examples:\n"
      "  graspack grasp --object paper --trials 100 --out results/grasp.csv\n"
      "  graspack grasp --object rattle --trials 1 --draw rattle.png --out rattle.csv\n"
      "  graspack grasp --scene instances/regression/scenes/overlapping.json --trials 20 --jaw-length-mm 30 --out mine.csv");
  auto* object = app.add_option("--object", o->objects,
                                 "paper (the paper's Figure 4 objects and overlapping objects), all, families (the seeded "
                                 "random shape families), or a comma list of shape names and overlapping")
                     ->capture_default_str();
  auto* scene = app.add_option("--scene", o->scene,
                 "A scene of your own instead of --object (JSON file, inline JSON, or a ground truth that "
                 "graspack render wrote): every trial renders it with a fresh seed and grasps its top (last) object")
      ->excludes(object);
  app.add_option("--objects", o->objects_dir,
                             "A folder of your own objects instead of --object: polygon files (.csv x_mm,y_mm per line, "
                             ".json {\"points_mm\": [[x, y], ...]}) and silhouette images (PNG, ...), one object per file, "
                             "each a row per trial named by the file's stem")
      ->check(CLI::ExistingDirectory)
      ->excludes(object)
      ->excludes(scene);
  app.add_option("--mask-length-mm", o->mask_length_mm, "Silhouette images are scaled so their box's longer side is this (mm)")
      ->check(finite_in(0.001, 1000.0))
      ->capture_default_str();
  auto* planner = app.add_option("--planner", o->planner,
                 "Grasp planners, a comma list (each meets the same scenes; with --image the default is antipodal): " + grasp::grasp_planner_names())
      ->check(CLI::Validator(
          [](std::string& v) {
            const auto names = parse_name_list(v);
            if (names.empty()) return std::string("no planner named");
            for (const auto& n : names)
              try {
                (void)grasp::make_grasp_planner(n);
              } catch (const std::invalid_argument& e) {
                return std::string(e.what());
              }
            return std::string();
          },
          "PLANNER[,PLANNER...]"))
      ->capture_default_str();
  app.add_flag("--bound", o->bound,
               "Also search the exact footprints for any grasp the judge accepts (column graspable: the bound on success)");
  app.add_option("--trials", o->trials, "Trials per object")->check(CLI::Range(1, 1000000))->capture_default_str();
  app.add_option("--noise", o->noise_list, "Sensor noise levels, comma list (grey levels, standard deviation)")
      ->capture_default_str();
  app.add_option("--illumination", o->illumination, "Uneven lighting strength (0..0.6)")
      ->check(finite_in(0.0, 0.6))
      ->capture_default_str();
  app.add_option("--shadow", o->shadow, "Soft shadows on (1) or off (0)")->check(zero_or_one())->capture_default_str();
  app.add_option("--seed", o->seed, "Base seed")->check(seed_check())->capture_default_str();
  auto control = std::make_shared<RunControl>();
  add_run_control(app, *control);
  add_gripper_options(app, o->gripper);
  app.add_option("--out", o->out, "CSV output, one row per trial")->capture_default_str();
  app.add_option("--draw", o->draw,
                 "Draw the first trial like the paper's Figure 5: grasp regions (red), supporting line (green), "
      "bounding boxes (light blue)");
  app.add_flag("--no-timing", o->no_timing, "Leave the timing columns empty (byte-identical CSV across runs)");
  auto* image = app.add_option("--image", photo->image,
                               "A real photo instead of rendered trials: model it, plan every whole object, write the grasps "
                               "(table mm and pixels, best first; no outcome: there is no ground truth) to --out and a "
                               "drawing to --draw. The table must be one smooth colour and show at the image border.")
                    ->excludes(object)
                    ->excludes(scene);
  app.add_option("--camera", photo->camera,
                 "With --image: the camera as JSON (file or inline): {\"height_mm\", \"x_mm\", \"y_mm\", \"yaw\" (pose "
                 "straight down over the table), \"fx\", \"fy\", \"cx\", \"cy\", \"k1\", \"k2\" (intrinsics, radial "
                 "distortion)}, each optional; a ground truth graspack render wrote works too")
      ->needs(image);
  return [o, control, photo, image, planner](const Context& ctx) {
    if (!image->empty()) {
      photo->planner = planner->count() ? o->planner : "antipodal";
      photo->gripper = o->gripper;
      photo->out = o->out;
      photo->draw = o->draw;
      const PhotoResult r = plan_photo(*photo, ctx.overwrite);
      fmt::print("{}", r.summary);
      return 0;
    }
    control->overwrite = ctx.overwrite;
    o->noises = parse_number_list(o->noise_list, 0, 50, "--noise");
    o->timing = !o->no_timing;
    const ExperimentRun run = run_sweep(*o, RunTarget{"", o->out, "", *control});
    fmt::print("{}", run.summary);
    return run.ok ? 0 : 1;
  };
}

}  // namespace graspack::app
