#pragma once
// An upper bound on the density any layout of a stream's items can reach in
// the tray: the bar (strip) relaxation of the 2D knapsack, solved as an
// integer program with GLPK (Debian's libglpk-dev).
//
// Not in the paper, which reports no bound. The area bound (item area / tray
// area) is 100 % on every Bischoff-Ratcliff stream, so it says nothing about
// how far an online planner is from what was possible.
//
// The relaxation (Scheithauer's bar relaxation, written as Valerio de
// Carvalho's arc-flow model): cut the tray into unit strips along a side.
// A layout puts an item of thickness b across the strips into b strips, each
// holding the item's length along the strip; each strip holds items whose
// lengths sum to at most the strip's length. So every layout gives a feasible
// point of
//     max  sum_t area_t (x_t0 + x_t1)
//     s.t. x_t0 + x_t1 <= n_t                   (copies of item size t)
//          flow of strip patterns: each unit of flow is one strip, a path
//          0 -> L through arcs of the pieces' lengths, at most the tray's
//          thickness of flow in total
//          flow on the arcs of piece j >= b_j x_j   (piece j = size t, rotation)
//          x integer
// with x_t0 / x_t1 the items of size t placed unrotated / rotated, and the
// optimum bounds every layout's area. Strips along the tray's length and
// strips along its width are two such systems; one program holds both over
// the same x, which is tighter than the smaller of two separate bounds.
// Strip flows stay continuous (a relaxation of a relaxation, still a bound).
//
// Margins (the paper's rule, jaws across the shorter side): the pieces are the
// enlarged boxes, the value their footprint, so the bound also covers the
// margin rule. The shared and jaws policies let zones overlap: not covered.
//
// Piece lengths and the strip length are measured in units of their greatest
// common divisor (1 mm on the published instances: 588 nodes along the tray's
// 587 mm). When that gives more than max_units nodes, lengths are rounded
// down to a coarser unit, which can only loosen the bound.
//
// The integer program is limited in branch-and-bound nodes (deterministic:
// the same input gives the same bound on any machine): at most node_limit,
// and fewer for larger models (node_work / columns), since each node's LP
// costs about the model's size. The small Bischoff-Ratcliff classes (BR1,
// 3 box types, about 1,000 columns) often finish; BR7 (20 types, 12,000
// columns) gets 8 nodes, where 100 more would gain about 0.1 points. A wall
// time limit is a safety only. A search stopped by either limit still
// reports a proven bound (the best open node's, never above the root LP),
// with status time_out.
#include <cstdint>
#include <string_view>
#include <vector>

#include "graspack/packing/online_packer.hpp"

namespace graspack::packing {

/// Limits of the integer program behind knapsack_bound.
struct BoundParameters {
  int node_limit = 500;         ///< most branch-and-bound nodes (a deterministic limit)
  double node_work = 100'000;   ///< and at most this / the model's columns of them
  double time_limit_s = 10.0;   ///< wall-clock safety, seconds: a hit makes the result machine-dependent
  int max_units = 1200;         ///< most arc-flow nodes along a strip; finer data is rounded down to fit
};

enum class BoundStatus {
  optimal,   ///< a layout reaches the bound: it is the knapsack's optimum
  bound,     ///< the relaxation was solved to optimality in both directions; a gap to the best layout remains
  time_out,  ///< a node or time limit stopped the solver; the bound holds but may be loose
};
std::string_view name(BoundStatus s);

struct KnapsackBound {
  double density = 0;         ///< upper bound on footprint area / tray area (0..1)
  double lp_density = 0;      ///< the same relaxation with x continuous (the root LP)
  double layout_density = 0;  ///< the densest layout found (offline global best fit), the bound's lower end
  BoundStatus status = BoundStatus::bound;
  std::int64_t nodes = 0;     ///< branch-and-bound nodes searched
};

/// Bounds the density of every layout of `items` in the tray under margins
/// `m` (none, or the paper's policy with a fixed jaw axis; anything else is an
/// invalid_argument). Items that fit the tray in neither orientation are
/// dropped, as the planners reject them.
KnapsackBound knapsack_bound(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m,
                             const BoundParameters& params = {});

}  // namespace graspack::packing
