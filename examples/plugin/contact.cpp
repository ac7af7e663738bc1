// The contact objective (contact.hpp) as a plugin: graspack --plugin libcontact.so ...
#include "contact.hpp"

#include "graspack/plugin/plugin.hpp"

namespace {
void register_contact(graspack::plugin::PluginHost& host) {
  host.objective("contact", graspack::packing::make_objective(contact::contact), contact::kSummary, "1.0");
}
}  // namespace

GRASPACK_PLUGIN(register_contact)
