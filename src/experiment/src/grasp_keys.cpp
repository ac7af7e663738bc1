// The grasp kind's keys, its outputs and its reader (an experiment file's [grasp]).
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <cmath>
#include <iostream>
#include <map>
#include <tuple>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "graspack/runner/options.hpp"
#include "graspack/instances/br_generator.hpp"
#include "sweep_reader.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/io/error.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/runner/schema.hpp"
#include "graspack/vision/table_region.hpp"
#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/experiment/grasp_photo.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/grasp/draw.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/oracle.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/outline_io.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/photoreal/photoreal.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
// The [grasp] section of an experiment file.
std::vector<io::OutputSpec> sweep_outputs(const GraspOptions& s, const std::string& out) {
  std::vector<io::OutputSpec> o = {{"rows", out}};
  if (!s.draw.empty()) o.push_back({"drawing", s.draw});
  return o;
}

const std::vector<Key>& sweep_keys(std::type_identity<GraspOptions>) {
  using T = KeyType;
  static const std::vector<Key> keys = [] {
    std::vector<Key> k = {
        {"", "output", "--out", T::path, "", "", "CSV output, one row per trial", "", "results/grasp.csv"},
        {"grasp", "objects", "--object", T::list, "", "paper", "paper (the paper's Figure 4 objects and overlapping objects), all, "
         "families (the seeded random shape families), or a list of shape names and overlapping"},
        {"grasp", "scene", "--scene", T::path, "", "", "A scene of one's own instead (JSON file, inline JSON, or a ground truth "
         "graspack render wrote): every trial renders it with a fresh seed and grasps its top (last) object", "--object"},
        {"grasp", "objects_dir", "--objects", T::path, "", "", "A folder of one's own objects instead: polygon files (.csv x_mm,y_mm "
         "per line, .json {\"points_mm\": [[x, y], ...]}) and silhouette images, one object per file named by its stem",
         "--object --scene"},
        {"grasp", "mask_length_mm", "--mask-length-mm", T::number, "mm", "80", "Silhouette images are scaled so their box's longer "
         "side is this"},
        {"grasp", "planner", "--planner", T::list, "", "hough", "Grasp planners, or all (every registered one), each meeting the same scenes; with image the default "
         "is antipodal; their names: graspack list planners"},
        {"grasp", "bound", "--bound", T::boolean, "", "false", "Also search the exact footprints for any grasp the judge accepts "
         "(column graspable: the bound on success)"},
        {"grasp", "trials", "--trials", T::integer, "", "100", "Trials per object and noise level"},
        {"grasp", "noise", "--noise", T::numbers, "grey levels", "2", "Sensor noise levels (standard deviation)"},
        {"grasp", "illumination", "--illumination", T::number, "", "0.25", "Uneven lighting strength (0..0.6)"},
        {"grasp", "shadow", "--shadow", T::boolean, "", "true", "Soft shadows on (1) or off (0)"},
        {"grasp", "seed", "--seed", T::integer, "", "1", "Base seed"},
        {"grasp", "engine", "--engine", T::text, "", "synthetic", "Render engine: synthetic (flat colours, fast) or povray "
         "(ray-traced photos by POV-Ray, cached; needs povray or the renders in render_cache)"},
        {"grasp", "material", "--material", T::list, "", "matte", "With engine povray: the objects' materials, each meeting the "
         "same scenes: matte, metal, wood, paper, or all"},
        {"grasp", "table", "--table", T::list, "", "grey", "With engine povray: the tables: grey, wood, granite, low_contrast, or all"},
        {"grasp", "tilt_deg", "--tilt-deg", T::numbers, "deg", "0", "With engine povray: camera tilts from straight down (0..45), "
         "the camera looking at the table's centre"},
        {"grasp", "thickness_mm", "--thickness-mm", T::number, "mm", "20", "With engine povray: how far the objects stand above the table"},
        {"grasp", "render_cache", "--render-cache", T::path, "", "~/.cache/graspack/renders", "With engine povray: the folder of "
         "renders by scene key (made when missing)"},
    };
    const std::vector<Key> gripper = gripper_keys("grasp");
    k.insert(k.end(), gripper.begin(), gripper.end());
    k.insert(k.end(), {
        {"grasp", "draw", "--draw", T::path, "", "", "Draw the first trial like the paper's Figure 5: grasp regions (red), "
         "supporting line (green), bounding boxes (light blue)"},
        {"grasp", "draw_trial", "--draw-trial", T::integer, "", "0", "With draw: the trial drawn instead of the first (a row's "
         "trial, of the first planner, noise level and object: name one object to draw its failures)"},
        {"grasp", "timing", "--no-timing", T::boolean, "", "true", "Fill the timing columns; off gives byte-identical CSVs"},
        {"grasp", "jobs", "--jobs", T::integer, "", "0", "Threads (0: all cores; timing runs use 1); results do not depend on it"},
        {"grasp", "image", "--image", T::path, "", "", "A real photo instead of rendered trials: model it, plan every whole object, "
         "write the grasps (table mm and pixels, best first; no outcome: there is no ground truth) and a drawing to draw",
         "--object --scene"},
        {"grasp", "camera", "--camera", T::text, "", "", "With image: the camera as JSON (file or inline): height_mm, x_mm, y_mm, yaw "
         "(pose straight down), fx, fy, cx, cy, k1, k2 (intrinsics, radial distortion), each optional; a ground truth "
         "graspack render wrote works too"},
        {"grasp", "table_roi", "--table-roi", T::text, "", "", "With image: the table's region: auto (found: the largest smooth region of "
         "one colour, what lies on it included), a polygon of pixels \"x,y x,y ...\" or a mask image (non-zero: table); the table's colour is learned along its edge, objects are looked for inside it and those "
         "its edge cuts are not planned"},
    });
    return k;
  }();
  return keys;
}

namespace {
/// The names of `key`, each one of `known` ("all": every one).
std::vector<std::string> names_of(const TomlReader& r, const toml::table& g, const char* key, const std::vector<std::string>& known) {
  const std::string text = r.list(g, key, known.front());
  if (text == "all") return known;
  std::vector<std::string> out = parse_name_list(text);
  for (const std::string& n : out)
    if (std::find(known.begin(), known.end(), n) == known.end())
      r.fail(g.get(key), fmt::format("'{}': unknown name '{}' (known: {})", key, n, fmt::join(known, ", ")));
  if (out.empty()) r.fail(g.get(key), fmt::format("'{}': no name given", key));
  return out;
}

// The photoreal keys: only with engine povray.
void read_look(const TomlReader& r, const toml::table& g, const SweepReader& in, GraspOptions& grasp) {
  grasp.engine = r.str(g, "engine", "synthetic");
  if (std::find(vision::render_engines().begin(), vision::render_engines().end(), grasp.engine) == vision::render_engines().end())
    r.fail(g.get("engine"), fmt::format("'engine': unknown engine '{}' (known: {})", grasp.engine, fmt::join(vision::render_engines(), ", ")));
  if (grasp.engine != "povray")
    for (const char* k : {"material", "table", "tilt_deg", "thickness_mm", "render_cache"})
      if (g.get(k)) r.fail(g.get(k), fmt::format("'{}' goes with engine = \"povray\"", k));
  grasp.materials = names_of(r, g, "material", vision::material_names());
  grasp.tables = names_of(r, g, "table", vision::table_finishes());
  grasp.tilts_deg = r.numbers(g, "tilt_deg", {0.0}, 0, 45);
  grasp.thickness_mm = r.number(g, "thickness_mm", 20, 0.5, 200);
  grasp.render_cache = g.get("render_cache") ? in.beside(r.str(g, "render_cache")) : photoreal::default_cache_dir();
}
}  // namespace

GraspOptions read_sweep(std::type_identity<GraspOptions>, const SweepReader& in) {
  const TomlReader& r = in.r;
  const toml::table& root = in.root;
  GraspOptions grasp;
  const toml::table& g = r.table(root, "grasp");
  r.only_keys(g, sweep_keys(std::type_identity<GraspOptions>{}), "grasp");
  grasp.gripper = r.gripper(g);
  grasp.objects = r.list(g, "objects", "paper");
  if (g.get("scene")) {
    if (g.get("objects")) r.fail(g.get("scene"), "give 'objects' or 'scene', not both");
    grasp.scene = in.beside(r.str(g, "scene"));
  }
  if (g.get("objects_dir")) {
    if (g.get("objects") || g.get("scene")) r.fail(g.get("objects_dir"), "give one of 'objects', 'scene' or 'objects_dir'");
    grasp.objects_dir = in.beside(r.str(g, "objects_dir"));
    if (in.make_streams && !std::filesystem::is_directory(grasp.objects_dir))
      r.fail(g.get("objects_dir"), fmt::format("'objects_dir': no folder '{}'", grasp.objects_dir));
  }
  grasp.mask_length_mm = r.number(g, "mask_length_mm", 80, 0.001, 1000);
  grasp.trials = static_cast<int>(r.integer(g, "trials", 100, 1, 1'000'000));
  grasp.seed = static_cast<std::uint64_t>(r.integer(g, "seed", 1, 0, INT64_MAX));
  grasp.jobs = static_cast<int>(r.integer(g, "jobs", 0, 0, 1024));
  grasp.noises = r.numbers(g, "noise", {2.0}, 0, 50);
  grasp.noise_list = fmt::format("{}", fmt::join(grasp.noises, ","));
  if (const toml::node* n = g.get("illumination")) {
    const auto v = n->value<double>();
    if (!v || !(*v >= 0 && *v <= 0.6)) r.fail(n, "'illumination' must be a number in 0..0.6");
    grasp.illumination = *v;
  }
  grasp.shadow = r.boolean(g, "shadow", true);
  read_look(r, g, in, grasp);
  grasp.image = r.str(g, "image", "");
  grasp.camera = r.str(g, "camera", "");
  if (!grasp.camera.empty() && grasp.image.empty()) r.fail(g.get("camera"), "'camera' goes with 'image'");
  grasp.table_roi = r.str(g, "table_roi", "");
  if (!grasp.table_roi.empty() && grasp.image.empty()) r.fail(g.get("table_roi"), "'table_roi' goes with 'image'");
  if (!grasp.table_roi.empty() && grasp.table_roi != vision::kAutoTableRegion && grasp.table_roi.find(',') == std::string::npos)
    grasp.table_roi = in.beside(grasp.table_roi);
  if (!grasp.image.empty() && (g.get("objects") || g.get("scene") || g.get("objects_dir")))
    r.fail(g.get("image"), "give 'image' or one of 'objects', 'scene', 'objects_dir', not both");
  if (!grasp.image.empty()) grasp.image = in.beside(grasp.image);
  grasp.planner = g.get("planner") || grasp.image.empty() ? r.planner_list(g) : std::string("antipodal");
  grasp.bound = r.boolean(g, "bound", false);
  grasp.draw = r.str(g, "draw", "");  // a PNG of the first trial, or of draw_trial
  grasp.draw_trial = static_cast<int>(r.integer(g, "draw_trial", 0, 0, grasp.trials - 1));
  if (g.get("draw_trial") && (grasp.draw.empty() || !grasp.image.empty()))
    r.fail(g.get("draw_trial"), "'draw_trial' goes with 'draw' on rendered trials");
  grasp.timing = r.boolean(g, "timing", true);
  grasp.out = in.x.output;
  const std::size_t objects = grasp.objects == "paper" ? 6 : grasp.objects == "all" || grasp.objects == "families" ? 32 : 1;  // upper bound
  in.check_cells(&g, parse_name_list(grasp.planner).size() * objects * static_cast<std::size_t>(grasp.trials) * grasp.noises.size() *
                         grasp.materials.size() * grasp.tables.size() * grasp.tilts_deg.size());
  return grasp;
}

std::string_view sweep_help(std::type_identity<GraspOptions>) {
  return
      "Plan parallel-jaw grasps from rendered camera images and check each one against the exact footprints:\n"
      "each trial renders a fresh scene (new seed, pose, noise), models the top object, plans, evaluates.\n"
      "Outcomes: success, collision_on_descent, no_contact, too_wide, not_antipodal, contact_too_short.\n"
      "Every flag is a key of an experiment file's [grasp] (graspack list keys).\n"
      "Examples:\n"
      "  graspack grasp --object paper --trials 100 --out results/grasp.csv\n"
      "  graspack grasp --object rattle --trials 1 --draw rattle.png --out rattle.csv\n"
      "  graspack grasp --object star --planner antipodal --trials 100 --draw-trial 7 --draw star7.png --out star.csv\n"
      "  graspack grasp --scene instances/regression/scenes/overlapping.json --trials 20 --jaw-length-mm 30 --out mine.csv";
}

}  // namespace graspack::experiment
