// A plugin that registers a name graspack already has.
#include "common.hpp"

namespace {
void add(graspack::plugin::PluginHost& host) {
  host.objective("bestfitDist", std::make_shared<test_plugin::Objective>([](const auto&) { return 0.0; }), "a clash", "0.1");
}
}  // namespace
GRASPACK_PLUGIN(add)
