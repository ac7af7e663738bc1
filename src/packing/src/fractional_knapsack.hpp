#pragma once
// The LP relaxation of a 0/1 knapsack with one constraint, solved exactly by
// Dantzig's greedy: pieces by value / weight, best first (stable), the last
// one that does not fit taken fractionally. The area bounds of the paper's
// margin rule (margin_lp_bound) and of the shared zones (zone_lp_bound).
#include <algorithm>
#include <vector>

namespace graspack::packing::detail {

struct KnapsackPiece {
  double value, weight;
};

/// The relaxation's optimum over `capacity`, divided by it and capped at 1.
inline double fractional_knapsack_share(std::vector<KnapsackPiece> pieces, double capacity) {
  std::stable_sort(pieces.begin(), pieces.end(), [](const KnapsackPiece& a, const KnapsackPiece& b) {
    return a.value * b.weight > b.value * a.weight;  // best ratio first
  });
  double room = capacity, value = 0;
  for (const KnapsackPiece& p : pieces) {
    if (p.weight <= room) {
      room -= p.weight;
      value += p.value;
    } else {
      value += p.value * room / p.weight;
      break;
    }
  }
  return std::min(1.0, value / capacity);
}

}  // namespace graspack::packing::detail
