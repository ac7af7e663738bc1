#pragma once
// The mock executor: tidy a table into a tray, one camera image per object.
//
// Baumgartl & Henrich, section 3 (the planning order) and section 4 (the
// tidy-up, Figure 5d): each step takes a fresh image of the table, models the
// objects, picks the topmost one (the first unoccluded model, largest first),
// plans its delivery on its bounding box, and only if a place was found plans
// the grasp. Execution adds seeded errors (ExecutionErrors); the grasp holds
// or fails by the exact ground-truth check of the grasp module; the object's
// real footprint lands in the tray where the errors put it. After every
// placement the tray is validated exactly (CGAL) and every stored object is
// checked for regrasping from a rendered image of the tray.
//
// graspack's own model of the physical steps:
//  - closing jaws centre the object between them (it slides across by the
//    grasp's centre offset), then it slips along the jaws and turns slightly;
//  - the robot then moves the gripper so the modelled box would land on the
//    planned box; positioning errors apply again at the place;
//  - a failed grasp leaves the object where it was; it is retried with a
//    fresh image up to `max_attempts` times, then left on the table, as is an
//    object with no place in the tray.
// Beyond the paper, TidyParams::loop closes the loop: the tray is modelled
// from its image after every placement, the next placement is planned on
// what was seen, and (correct) an object seen breaking the tray's rules is
// regrasped and re-placed (executor/observe.hpp; docs/method.md, "The tidy-up").
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "graspack/grasp/evaluate.hpp"
#include "graspack/packing/online_packer.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"

namespace graspack::executor {

/// Standard deviations of the robot's errors (Gaussian, seeded).
struct ExecutionErrors {
  double position_mm = 0;  ///< gripper position, each axis, at pick and at place
  double yaw_deg = 0;      ///< gripper yaw, at pick and at place
  double opening_mm = 0;   ///< gripper opening
  double slip_mm = 0;      ///< object sliding along the jaws once grasped
  double slip_deg = 0;     ///< object turning in the grip
  static ExecutionErrors level(const std::string& name);  ///< none, low, medium, high
};

/// A safety margin sized from the robot's errors instead of fixed (beyond
/// the paper): how far an object lands from its planned box, per axis,
///     sigma = sqrt(2 position^2 + slip^2 + (half_length * turn)^2),
///     turn  = sqrt(2 yaw^2 + slip_turn^2)   (radians),
/// since the gripper errs at pick and at place, the object slips once along
/// the jaws, and the yaw errors turn it about the grip near its centre, which
/// moves its ends by the half-length times the angle. Two neighbours err
/// independently, so their gap must cover sqrt(2) sigma of relative motion:
///     margin = max(floor_mm, k * sqrt(2) * sigma).
/// half_length_mm 50 is half a typical library object's long side (median
/// 42 mm, the remote control's 85 mm); the opening error changes whether a
/// grasp holds, not where the object lands, and is left out. The floor
/// keeps the fixed margin's allowance for the modeller's box error. With
/// k = 2: none and low 4 mm (the floor), medium 6.5 mm, high 19.5 mm.
double error_safety_mm(const ExecutionErrors& e, double k = 2.0, double half_length_mm = 50.0, double floor_mm = 4.0);

/// The jaws' clearance at a pick sized from the robot's errors (beyond the
/// paper): each jaw comes down off its planned line by
///     sigma = sqrt(position^2 + (opening / 2)^2 + (jaw_length / 2 * yaw)^2)
/// (the gripper's position across the jaws, half the opening error, and the
/// yaw turning the jaw's ends), so opening k sigma wider than the object on
/// each side keeps the jaws off it:
///     clearance = max(floor_mm, k * sigma).
/// The gripper's own 2 mm is the floor; with k = 1.5 only the high error
/// level opens wider (4.7 mm). The tray's jaw zones keep the gripper's own
/// clearance: stored objects lie a safety margin beyond them.
double error_clearance_mm(const ExecutionErrors& e, double k, double jaw_length_mm, double floor_mm);

/// What the executor does with the tray between placements (beyond the paper).
enum class TrayLoop {
  open,     ///< plan on where the objects were planned to go (the paper)
  observe,  ///< model the tray after every placement; plan on the observed boxes
  correct,  ///< observe, and regrasp and re-place an object seen breaking the tray's rules
};
std::string_view name(TrayLoop loop);
/// "open", "observe" or "correct"; throws std::invalid_argument otherwise.
TrayLoop tray_loop_named(const std::string& name);

/// Which object the tidy-up picks next among those it can pick (whole, with
/// nothing on them; beyond the paper, issue 44).
enum class PickOrder {
  paper,       ///< the topmost found first (the modeller's order: unoccluded, larger first)
  best_place,  ///< the one the delivery planner places best now (packing::place_best)
};
std::string_view name(PickOrder order);
/// "paper" or "best_place"; throws std::invalid_argument otherwise.
PickOrder pick_order_named(const std::string& name);

/// Seeded faults besides the Gaussian errors (beyond the paper), each drawn
/// from its own stream so that adding one leaves the other draws alone.
struct Faults {
  double slip = 0;      ///< probability that an object slides after release ...
  double slip_mm = 12;  ///< ... by 0.5-1 times this, in a random direction, turning up to 5 degrees
  double drop = 0;      ///< probability that it drops on the way: lands 10-40 mm off, turned up to 45 degrees
  double noise = 0;     ///< probability that an image of the tray comes with a burst of noise
  [[nodiscard]] bool any() const noexcept { return slip > 0 || drop > 0 || noise > 0; }
  /// "slip:P,drop:P,noise:P" (any subset; P in [0, 1]), or "none".
  static Faults parse(const std::string& text);
};

struct TidyParams {
  double tray_w_mm = 380, tray_h_mm = 280;  ///< the tray beside the table
  /// bestfitDist with the gripper's jaw margins under the `shared` policy
  /// (neighbours' jaw zones may share a strip) and a 4 mm safety margin: the
  /// modelled box is a little off the real one and the robot errs, so objects
  /// keep 4 mm from each other, from each other's jaw zones and from the
  /// walls (the paper's rule with 2 mm kept 4 mm between objects and 2 from
  /// the walls; in the tidy experiment this moves more objects with fewer
  /// collisions at every error level). The zones run along the whole jaw
  /// sides; the jaw axis stays fixed. Under `jaws` and `jaws_outer` the tray
  /// check, the observation and the regrasps use their short zones, the
  /// regrasp closing there; with the table's rattles and ellipses that
  /// regrasps 9-22 points fewer objects for no significant gain in objects
  /// moved (experiments/tidy_policies.toml), so `shared` is the default.
  packing::PackParameters packing{packing::Algorithm::named("bestfitDist"), packing::SplitRule::maximal,
                                  packing::Margins{packing::Gripper{}.jaw_thickness_mm, packing::Gripper{}.jaw_clearance_mm,
                                                   4.0, packing::MarginPolicy::shared},
                                  false};
  packing::Gripper gripper;
  std::string planner = "hough";  ///< a registered grasp planner (graspack/grasp/grasp_planner.hpp)
  ExecutionErrors errors;
  /// The jaws' clearance at a pick from the table (mm; error_clearance_mm);
  /// 0 or less: the gripper's own. Where the wider jaws find no grasp, the
  /// planner tries again with the gripper's own clearance.
  double pick_clearance_mm = 0;
  int max_attempts = 3;   ///< grasp attempts per object
  bool regrasp_check = true;
  /// open: the paper's executor. observe and correct take a camera image of
  /// the tray after every placement (the image the regrasp check models),
  /// match it to the stored objects (executor/observe.hpp) and plan the next
  /// placement on the observed boxes (OnlinePacker::observe). correct also
  /// acts on what it sees: the newest object involved in a violation
  /// (outside the walls, overlapping, in a jaw zone, not seen, no regrasp
  /// planned) is regrasped from the tray and re-placed where the planner
  /// finds room around the others as seen; with no room it is set aside.
  TrayLoop loop = TrayLoop::open;
  PickOrder pick_order = PickOrder::paper;
  int max_corrections = 4;  ///< correct: re-placements per step before the object is set aside
  double observe_clearance_mm = 1.0;  ///< ObserveParams::clearance_mm
  /// The modeller of the loop's tray images. Its detection grid is 4 pixels
  /// (2.9 mm on the tray camera), not the table's 8: stored objects lie a
  /// few millimetres apart, and the coarser grid merges two neighbours of
  /// one colour into one blob, so one of them goes unseen and is taken for
  /// not regraspable. The open executor's regrasp check keeps the default,
  /// as before.
  vision::ModellerParams tray_modeller{4};
  Faults faults;
};

/// A step's object found no place in the tray.
struct NoPlace {
  friend bool operator==(NoPlace, NoPlace) = default;
};
/// What became of a step: no place, no grasp planned (why), or the grasp's
/// outcome at execution (success included).
using StepOutcome = std::variant<NoPlace, grasp::PlanStatus, grasp::Outcome>;
/// The CSV label: no_place, plan:<status>, or the outcome's name.
std::string to_string(const StepOutcome& o);

struct Step {
  int step = 0;
  int object = -1;               ///< index in the table scene
  std::string name;
  StepOutcome outcome;
  bool placed = false;
  double x_mm = 0, y_mm = 0, yaw_deg = 0;  ///< real pose of the object's box in the tray
  double pos_err_mm = 0;         ///< real box centre minus planned box centre
  bool collision = false;        ///< the real footprint overlaps another or leaves the tray
  int regraspable = 0;           ///< stored objects that can be regrasped after this step
  int stored = 0;                ///< objects in the tray after this step
  double plan_ms = 0;            ///< model + delivery + grasp planning
  // Under observe and correct:
  std::string action = "place";  ///< place; replace (a correction), set_aside, keep (no grasp to correct it)
  int round = 0;                 ///< 0 for the step's placement, 1, 2, ... for its corrections
  std::string fault;             ///< the fault injected at this action (slip, drop, noise, noise+...); empty for none
  std::string seen;              ///< what the tray's image showed wrong after this action ("; "-separated), empty if nothing
  int issues = 0;                ///< violations seen after this action
  double observe_ms = 0;         ///< matching the tray's models and checking them (the added cost)
};

struct TidySummary {
  int objects = 0, moved = 0, left_behind = 0, collisions = 0, regraspable = 0, steps = 0;
  double density = 0;            ///< real footprint area in the tray / tray area (exact, rounded)
  bool tray_valid = true;        ///< the final tray passes the exact validator
  std::string first_violation;
  // Under observe and correct:
  int corrections = 0;           ///< re-placements
  int set_aside = 0;             ///< objects taken out of the tray for want of a place to correct them to
  int faults = 0;                ///< faults injected
  int faults_seen = 0;           ///< of them, followed by something seen wrong in the tray's image
  int issues_left = 0;           ///< violations the last image of the tray still showed
  /// The final tray fails the exact check and the last image showed nothing
  /// wrong: an invalid tray nobody reported (always so under open).
  bool invalid_unreported = false;
};

struct TidyResult {
  std::vector<Step> steps;
  TidySummary summary;
  vision::Scene tray_scene;      ///< the final tray, for drawing (Figure 5d)
  /// Per step that modelled an object (when asked for): the table camera's
  /// image with the chosen model's box and the planned grasp drawn, and the
  /// table as a scene file (vision::scene_spec_json), so the step's image can
  /// be modelled again (`graspack render --scene FILE --model`).
  struct StepImage {
    int step = 0;
    cv::Mat image;
    std::string scene_json;
  };
  std::vector<StepImage> step_images;
  /// Under observe and correct (when asked for): each image of the tray the
  /// loop looked at, the observed boxes drawn (green, red when in a
  /// violation) with their jaw zones, named "SS_R" by step and round.
  std::vector<std::pair<std::string, cv::Mat>> tray_images;
};

/// A table of `n` objects from the library at seeded poses (some touching or overlapping).
vision::Scene random_table(int n, std::uint64_t seed);

TidyResult tidy(const vision::Scene& table, const TidyParams& params, std::uint64_t seed, bool keep_images = false);

}  // namespace graspack::executor
