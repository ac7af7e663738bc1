#pragma once
// Turns the packer's layouts (integer micrometres) into validator input.
// Integers up to 2^53 are exact doubles, so nothing is rounded on the way.
#include "graspack/packing/layout_io.hpp"
#include "graspack/packing/online_packer.hpp"
#include "graspack/validation/validator.hpp"

namespace graspack::validation {

/// What each policy promises (packing::MarginPolicy), as the validator
/// checks it: the jaw zones of packing::jaw_zones() free of other items and
/// inside the tray; with a safety margin, packing::safety_zone() free of other
/// items and walls; the free regions cover the tray less the enlarged boxes
/// (`paper`) or less the footprints (`shared`, `jaws`: the regions free of
/// items, in which zones may lie).
LayoutInput from_layout(const packing::Layout& layout);
LayoutInput from_stored(const packing::StoredLayout& layout);

}  // namespace graspack::validation
