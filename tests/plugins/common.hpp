#pragma once
// What the test plugins share: an objective written against the header
// alone (no graspack library linked), as small as a plugin gets.
#include <functional>
#include <stdexcept>

#include "graspack/packing/objective.hpp"
#include "graspack/plugin/plugin.hpp"

namespace test_plugin {
class Objective final : public graspack::packing::ObjectiveFunction {
 public:
  explicit Objective(std::function<double(const graspack::packing::PlacementCandidate&)> f) : f_(std::move(f)) {}
  [[nodiscard]] graspack::packing::Score score(const graspack::packing::PlacementCandidate& c) const override { return f_(c); }

 private:
  std::function<double(const graspack::packing::PlacementCandidate&)> f_;
};
}  // namespace test_plugin
