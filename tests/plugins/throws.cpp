// A plugin whose objective throws on boxes wider than 100 mm: its cells
// become failed rows, the others are written.
#include <limits>

#include "common.hpp"

namespace {
void add(graspack::plugin::PluginHost& host) {
  host.objective("throws_on_wide", std::make_shared<test_plugin::Objective>([](const auto& c) -> double {
                   if (c.box.w > 100'000) throw std::runtime_error("this objective does not take boxes wider than 100 mm");
                   return 0;
                 }),
                 "throws on wide boxes", "0.1");
  host.objective("nan_score", std::make_shared<test_plugin::Objective>([](const auto&) { return std::numeric_limits<double>::quiet_NaN(); }), "scores NaN", "0.1");
}
}  // namespace
GRASPACK_PLUGIN(add)
