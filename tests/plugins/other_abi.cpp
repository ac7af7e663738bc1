// A plugin built against another graspack: its stamp differs.
#include "common.hpp"

extern "C" const char* graspack_plugin_abi() { return "graspack 0.0.1 GNU 9 c++20"; }
extern "C" void graspack_plugin_register(graspack::plugin::PluginHost&) {}
