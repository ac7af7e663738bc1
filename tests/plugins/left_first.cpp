// A well-behaved plugin: the box as far left as it goes, then as low.
#include "common.hpp"

namespace {
void add(graspack::plugin::PluginHost& host) {
  host.objective("left_first",
                 std::make_shared<test_plugin::Objective>([](const auto& c) { return static_cast<double>(c.box.x) * 1e6 + static_cast<double>(c.box.y); }),
                 "leftmost, then lowest", "0.1");
}
}  // namespace
GRASPACK_PLUGIN(add)
