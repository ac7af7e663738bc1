#pragma once
// Looking at the tray (beyond the paper, which plans every placement on where
// earlier objects were planned to go): the objects modelled from one camera
// image of the tray are matched to the objects the executor stored there, and
// what it sees is checked against the tray's rules before the next placement
// is planned on it.
//
// Everything here works on what the camera shows (the modeller's minimum
// boxes), never on the ground truth: the exact validator judges the tray
// afterwards, and the two can disagree by the modeller's error.
#include <array>
#include <string>
#include <vector>

#include "graspack/packing/online_packer.hpp"
#include "graspack/vision/modeller.hpp"

namespace graspack::executor {

struct ObserveParams {
  double tray_w_mm = 380, tray_h_mm = 280;
  double zone_depth_mm = 10;  ///< jaw + clearance: how deep a jaw zone is, beside the box's w sides (its long ones but see square_ratio)
  /// Objects seen closer than this to each other, to a jaw zone or to a wall
  /// count as a violation: the modeller's boxes are about half a pixel of
  /// the tray camera (0.7 mm per pixel) off, and a violation missed leaves an
  /// invalid tray, while a false alarm costs one re-placement.
  double clearance_mm = 1.0;
  /// An object seen further than this from where it should be is reported
  /// (a slip, a drop), even when it breaks no rule.
  double off_mm = 5;
  /// A box whose short side is over this fraction of its long side is taken
  /// as square: its sides are turned to the jaw axis it was stored with
  /// (then w < h, and the jaw zones lie beside the w sides still).
  double square_ratio = 0.9;
};

/// What one stored object's observation breaks, or that it was not seen.
struct TrayIssue {
  /// no_regrasp: the grasp planner finds no grasp on the object's model
  /// (the executor adds it; observe_tray does not plan grasps).
  enum class Kind { outside, overlap, zone_blocked, zone_outside, unseen, unexplained, no_regrasp, off_target };
  Kind kind = Kind::overlap;
  int slot = -1;   ///< the stored object it concerns (its position in the tray)
  int other = -1;  ///< the other stored object (overlap, zone_blocked, unseen: the one over it), or -1
  double mm = 0;   ///< penetration, distance outside, or distance off target
  [[nodiscard]] bool violation() const noexcept { return kind != Kind::off_target; }
};
/// One line; `names` (per slot, optional) name the objects, else "slot N".
std::string describe(const TrayIssue& issue, const std::vector<std::string>& names = {});

struct TrayObservation {
  std::vector<int> model_of;       ///< per stored object: the matching model, or -1 when unseen
  std::vector<vision::Box> boxes;  ///< per stored object: the observed box, or the expected one when unseen
  std::vector<TrayIssue> issues;   ///< in the order found: per object, then per pair
  int unexplained_models = 0;      ///< models that match no stored object (noise, a split object)
  /// The stored objects as the delivery planner should see them (for
  /// OnlinePacker::observe): each observed box's axis-aligned bounding
  /// rectangle, jaws across its shorter side.
  std::vector<packing::TrayItem> tray_items;
};

/// Where a stored object's jaw zones lie along its jaw sides (the box's w
/// sides), as the delivery planner's margin policy reserved them: along the
/// whole side (`shared`, `length_mm` 0), or `length_mm` long and centred
/// `u_mm` from the box's centre (`jaws`: 0, the side's middle; `jaws_outer`:
/// toward the side's end nearer a wall). u_mm runs along the direction
/// `angle` points: the planned box's, so a box seen or carried half a turn
/// round keeps its zone at the same end of the object.
struct ZonePlace {
  double angle = 0;      ///< rad: the direction u_mm is measured along
  double u_mm = 0;       ///< the zone's centre along the side, from the box's centre
  double length_mm = 0;  ///< 0: the whole side
};
/// `b` turned a quarter turn (w and h swapped) when it is nearly square
/// (h over `square_ratio` of w) and the turn brings its w sides nearer
/// `angle`, the direction they had when the object was stored: such a box
/// has no telling long side, so it keeps the jaw axis it was stored with.
vision::Box square_to(vision::Box b, double angle, double square_ratio);
/// The place's centre along b's w sides in b's own frame (u_mm, its sign
/// turned when b points the other way).
double zone_offset(const vision::Box& b, const ZonePlace& place);
/// The two jaw zones, `depth` deep, beside b's w sides, where `place` puts them.
std::array<vision::Box, 2> jaw_zone_boxes(const vision::Box& b, double depth, const ZonePlace& place = {});

/// Matches `models` (of a tray image, in tray millimetres) to the stored
/// objects, which should lie at `expected` (their planned boxes, or where
/// they were last seen): nearest box centre first, within half the larger
/// long side plus 15 mm; objects and models left over are paired nearest
/// first (an object that dropped far), so only a count that differs leaves
/// an object unseen or a model unexplained. Then checks what was seen: every
/// box inside the walls, boxes disjoint, every jaw zone inside the walls and
/// free of other boxes (all beyond the tolerance), and each object near its
/// expected place. `zone_places` (per stored object; empty: every zone
/// along its whole side) say where each object's jaw zones lie.
TrayObservation observe_tray(const std::vector<vision::ObjectModel>& models, const std::vector<vision::Box>& expected,
                             const ObserveParams& params, const std::vector<ZonePlace>& zone_places = {});

/// Penetration depth of two oriented boxes: their overlap (mm) along the
/// axis of least overlap among the four box axes; <= 0 when they are apart.
double box_penetration(const vision::Box& a, const vision::Box& b);

}  // namespace graspack::executor
