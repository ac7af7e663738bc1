#pragma once
// The graspack command as a library call: a program of one's own registers
// its algorithms (graspack/packing/objective.hpp, algorithm.hpp,
// graspack/grasp/grasp_planner.hpp) and then hands its command line to
// graspack, getting every subcommand (run, pack, compare, ...) with them.
//
//   int main(int argc, char** argv) {
//     graspack::packing::register_objective("mine", my_objective, "what it does", "1.0");
//     return graspack::app::run_cli(argc, argv);
//   }
namespace graspack::app {

/// Parses `argv` as `graspack` does and runs the subcommand; returns the
/// exit code (0 ok, 1 a failed check, 2 bad input).
int run_cli(int argc, char** argv);

}  // namespace graspack::app
