// The contact objective (contact.hpp) in a program of one's own: graspack's
// whole command line (run, compare, pack, ...) with one objective more.
//   build/plugin/my_graspack run examples/plugin/contact.toml
#include "contact.hpp"

#include "graspack/app/cli.hpp"

int main(int argc, char** argv) {
  graspack::packing::register_objective("contact", graspack::packing::make_objective(contact::contact), contact::kSummary, "1.0");
  return graspack::app::run_cli(argc, argv);
}
