#pragma once
// The seeded random families behind make_shape (shapes.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "graspack/vision/shapes.hpp"

namespace graspack::vision::detail {

/// The families make_family builds, in the order results list them.
const std::vector<std::string>& seeded_families();
/// Draws family `name`'s member `seed`, its box's longer side `length_mm`
/// (0: 60-100 mm, drawn from the seed); false when no family has the name.
bool make_family(const std::string& name, std::uint64_t seed, double length_mm, Shape& s);

}  // namespace graspack::vision::detail
