#pragma once
// The stored objects' jaw zones and the exact check of the tray (tidy.cpp).
#include <vector>

#include "graspack/executor/observe.hpp"
#include "graspack/executor/tidy.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/validation/validator.hpp"
#include "graspack/vision/modeller.hpp"

namespace graspack::executor::detail {

validation::Polygon to_polygon(const vision::Polygon2& p);

/// Jaw zones of a stored object: beside the long sides of a box, along the
/// whole side or where `place` puts them (observe.hpp).
std::vector<validation::Polygon> jaw_zones(const vision::Box& b, double depth, const ZonePlace& place);

/// Where the delivery planner reserved the jaw zones of `place`'s item,
/// in the frame of its planned box (angle `planned_angle`, centred on the
/// item): along the whole side, or (jaws, jaws_outer) the zone's centre and
/// length along it.
ZonePlace zone_place(const packing::Placement& place, const TidyParams& p, double planned_angle);

/// The regrasp of a stored object whose jaw zones lie at one place (jaws,
/// jaws_outer) is the one grasp the tray keeps room for: across the zoned sides at the zones' centre, the jaws
/// opened to the modelled box's width plus the gripper's clearance (so each
/// jaw comes down inside its zone), closing on whatever the object is there.
/// (The planner's own grasp slid there kept its opening, made for the
/// object's width where the planner found it: a rattle's jaws then came
/// down on its head.) A nearly square box turns to the sides the zones were
/// planned on, as the tray's observation does.
grasp::Grasp grasp_at_zones(vision::Box box, const ZonePlace& place, const packing::Gripper& gripper, double square_ratio);

/// The exact check of the tray: real footprints, and jaw zones beside the
/// long sides of the box the executor would regrasp each object by (`boxes`):
/// under open the table's model carried along by the real motion; under
/// observe and correct the model of the last image of the tray that showed
/// it. (The real minimum box would not do: a shaker's is nearly square and
/// its angle arbitrary.)
validation::Report check_tray(const std::vector<vision::TruthObject>& stored, const std::vector<vision::Box>& boxes,
                              const std::vector<ZonePlace>& places, const TidyParams& p);

}  // namespace graspack::executor::detail
