// graspack list: what is registered, built in and loaded from plugins.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "graspack/experiment/listing.hpp"

namespace graspack::app {

Runner add_list(CLI::App& app) {
  struct Options {
    std::string what, format = "text";
  };
  auto o = std::make_shared<Options>();
  app.description(
      "List what is registered: the packing algorithms (built in and from --plugin, with their capabilities),\n"
      "the objectives of the paper's free-region planner among them, the grasp planners, the experiment kinds.\n"
      "Examples:\n"
      "  graspack list algorithms\n"
      "  graspack list planners --format csv");
  app.add_option("what", o->what, "algorithms, objectives, planners, kinds, or keys (of every kind: its files' keys and its flags)")
      ->required()
      ->check(CLI::IsMember({"algorithms", "objectives", "planners", "kinds", "keys"}));
  app.add_option("--format", o->format, "text, csv or json")->check(CLI::IsMember({"text", "csv", "json"}))->capture_default_str();
  return [o](const Context&) {
    std::cout << experiment::format_listing(experiment::list_registered(o->what), o->format);
    return 0;
  };
}

}  // namespace graspack::app
