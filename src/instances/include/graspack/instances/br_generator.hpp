#pragma once
// The Bischoff-Ratcliff container-loading instance generator.
//
// Source: E. E. Bischoff and M. S. W. Ratcliff, "Issues in the development of
// approaches to container loading", Omega 23(4), 1995 (classes BR1-BR7, the
// OR-Library files thpack1..7), extended by A. P. Davies and E. E. Bischoff to
// BR0 and BR8-BR15. The Baumgartl-Henrich paper evaluates its delivery planner
// on these instances (section 4). graspack reproduces the published files
// number for number (tests/instances_test.cpp checks all 700 problems).
#include <array>
#include <string>
#include <string_view>

#include "graspack/instances/problem.hpp"

namespace graspack::instances {

struct BrClass {
  static constexpr int kFirst = 0;
  static constexpr int kLast = 15;
  static constexpr int kProblems = 100;
  /// Box types per class BR0..BR15.
  static constexpr std::array<int, 16> kBoxTypes = {1, 3, 5, 8, 10, 12, 15, 20, 30, 40, 50, 60, 70, 80, 90, 100};
  static constexpr std::array<int, 3> kContainer = {587, 233, 220};
  static constexpr std::array<int, 3> kMinDim = {30, 25, 20};
  static constexpr std::array<int, 3> kMaxDim = {120, 100, 80};
  static constexpr std::int64_t kFirstSeed = 2502505;  ///< seed of problem 1; problem p adds 100 (p - 1)
  static constexpr int kDiscardedDraws = 10;

  /// Parses "BR3" (case-insensitive) or "3"; throws std::invalid_argument.
  static int parse(std::string_view name);
  static std::string name(int br_class) { return "BR" + std::to_string(br_class); }
  static std::int64_t seed_of(int problem) { return kFirstSeed + 100 * std::int64_t{problem - 1}; }
};

/// Generates problem `problem` (1..100) of class `br_class` (0..15).
Problem generate_br_problem(int br_class, int problem);

}  // namespace graspack::instances
