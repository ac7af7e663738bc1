#pragma once
// Synthetic camera scenes with exact ground truth. Objects are footprints on
// the table with a pose; later objects lie on top of earlier ones (they may
// touch or overlap, as in the paper's Figure 5c). Every scene renders
// identically from its seed.
#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "graspack/vision/camera.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/shapes.hpp"

namespace graspack::vision {

struct RenderParams {
  double noise = 2.0;           ///< sensor noise, standard deviation in grey levels (0..255)
  double blur = 0.7;            ///< Gaussian blur sigma, pixels (optics); 0 = none
  double illumination = 0.25;   ///< strength of the uneven lighting: gain varies by about +-this over the image
  double table_texture = 6.0;   ///< amplitude of the table's texture, grey levels
  double object_texture = 8.0;  ///< amplitude of the objects' stripes and speckle, grey levels
  bool shadow = false;          ///< soft shadows cast on the table
  double shadow_strength = 0.3; ///< darkening at the shadow's core (0..0.5)
  double shadow_offset_mm = 4;  ///< shift of the shadow from the object
  std::array<int, 3> table_colour = {105, 125, 110};  ///< BGR, a muted green-grey desk
  /// Who draws the image: "synthetic" (render() below: flat colours, fast) or
  /// "povray" (graspack/photoreal: a ray-traced photo with area lights, soft
  /// shadows, materials and object thickness; noise and blur as here).
  std::string engine = "synthetic";
  /// The table's surface under the povray engine (table_finishes()); the
  /// synthetic engine uses table_colour and table_texture instead.
  std::string table = "grey";
};

/// The render engines, the photoreal tables and the object materials, in the
/// order documented (the scene reader accepts exactly these names).
const std::vector<std::string>& render_engines();
/// grey (a light grey board), wood, granite (a speckled stone), low_contrast
/// (the colour of the scene's first object, halfway to grey).
const std::vector<std::string>& table_finishes();
/// matte (painted plastic), metal (polished steel: reflections and
/// highlights), wood, paper (white, thin): what objects are made of. The
/// scene reader also takes "chessboard", a calibration target: black and
/// white squares of square_mm from the corner of the footprint's box.
const std::vector<std::string>& material_names();

struct SceneObject {
  ShapeSpec spec;
  double x_mm = 0, y_mm = 0, theta = 0;  ///< pose on the table (rad)
  std::array<int, 3> colour{};           ///< BGR; all zero = the shape's default
  bool has_colour = false;
  /// What the povray engine makes it of (material_names()) and how far it
  /// stands above the table: the footprint extruded. The synthetic engine
  /// draws the footprint alone.
  std::string material = "matte";
  double thickness_mm = 20;
  double square_mm = 20;  ///< the chessboard's squares
};

struct Scene {
  std::uint64_t seed = 1;
  Camera camera = Camera::looking_down();
  RenderParams render;
  std::vector<SceneObject> objects;
};

/// Ground truth of one object: its footprint parts in table millimetres and
/// the minimum-area box around them.
struct TruthObject {
  std::string name;
  double x_mm = 0, y_mm = 0, theta = 0;
  std::vector<Polygon2> parts;
  std::vector<Polygon2> holes;  ///< cut out of the parts' union
  bool straight_sides = true;
  double box_cx = 0, box_cy = 0, box_w = 0, box_h = 0, box_angle = 0;  ///< w >= h, angle of the w side (rad)
};

std::vector<TruthObject> ground_truth(const Scene& scene);

/// A random pile of `n` objects (1..12) under the default camera: shapes drawn
/// from `names` without repeats while the list allows (two objects of one
/// colour merge into one blob, the modeller's known limit), the first near
/// the image centre, each later one 15-40 mm from a random earlier one's
/// centre at a random angle, so it lies on the pile. Later objects lie on
/// top. Deterministic for a seed.
Scene random_pile(const std::vector<std::string>& names, int n, std::uint64_t seed);

/// Per object, the fraction of its image footprint (pixels more than half
/// covered) that later objects cover: 0 for an object nothing lies on.
std::vector<double> hidden_fraction(const Scene& scene);

/// Renders the scene (8-bit BGR, the camera's size). Deterministic for a seed.
cv::Mat render(const Scene& scene);

/// Parses a scene spec: a JSON object (inline, starting with '{'), a path to
/// a JSON file, or a library shape name (one object under the camera).
/// `what` names the source in errors. Throws io::InputError.
Scene parse_scene(const std::string& spec, std::uint64_t seed_if_missing = 1);
/// A scene from JSON text; `source` names it in errors.
Scene parse_scene_json(const std::string& text, const std::string& source, std::uint64_t seed_if_missing = 1);
/// A camera looking straight down at the table (JSON inline or a file):
///   {"height_mm": 500, "x_mm": 0, "y_mm": 0, "yaw": 0,      pose over the table (mm, rad)
///    "width": 640, "height": 480, "fx": 600, "fy": 600,      intrinsics (pixels)
///    "cx": 319.5, "cy": 239.5, "k1": 0, "k2": 0}             principal point, radial distortion
/// Every key is optional (the defaults are the simulated wrist camera; width
/// and height default to the given image size). A scene file or a ground
/// truth that graspack render wrote is accepted too (its camera is used).
Camera parse_camera(const std::string& spec, int width, int height);
/// Checks every object lies wholly inside the image; throws io::InputError naming it.
void check_scene_in_view(const Scene& scene, const std::string& source);

/// The scene and its ground truth as JSON (objects, poses, footprints in mm, camera).
std::string scene_truth_json(const Scene& scene);
/// The scene alone, as a scene file (parse_scene reads it back to the same
/// scene): the "scene" part of scene_truth_json, without the ground truth.
std::string scene_spec_json(const Scene& scene);

/// The modeller's parameters for an image of `scene`: the synthetic engine
/// draws objects without height, so the raised-tops stage, which can find
/// nothing there, is skipped (on the shape families it costs about 0.4 ms
/// an image, mostly spent telling shadows from side faces).
ModellerParams modeller_params_for(const Scene& scene);

}  // namespace graspack::vision
