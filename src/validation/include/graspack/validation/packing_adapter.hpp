#pragma once
// Turns the packer's layouts (integer micrometres) into validator input.
// Integers up to 2^53 are exact doubles, so nothing is rounded on the way.
#include "graspack/packing/layout_io.hpp"
#include "graspack/packing/online_packer.hpp"
#include "graspack/validation/validator.hpp"

namespace graspack::validation {

/// The two jaw zones of a placed item: strips as long as the jaw sides and
/// jaw + clearance deep, on the sides along `jaw_axis`. Empty without margins.
std::vector<Polygon> jaw_zones(const packing::Rect& item, packing::Axis jaw_axis, packing::Length depth);

LayoutInput from_layout(const packing::Layout& layout);
LayoutInput from_stored(const packing::StoredLayout& layout);

}  // namespace graspack::validation
