#pragma once
// Delivery with lookahead: the planner sees the next K items of the stream
// and chooses which one to place, and where (issue 44). A tidying robot sees
// the whole table in its first image, so every object nothing lies on can
// be picked next; the online packing literature calls this lookahead
// (Grove, "Online bin packing with lookahead", SODA 1995; the lookahead
// variants of Zhao et al., AAAI 2021, and of Packing Configuration Trees,
// ICLR 2022).
//
// Each step asks the online planner (OnlinePacker, so every algorithm of the
// paper's family, margin policy and jaw-axis rule) where each window item
// would go, on a copy of the tray, and keeps one:
//   - greedy: the (item, place) the planner's objective scores lowest over
//     the window (the user's registered objectives included), equal scores
//     going to the larger footprint, then to the earlier arrival;
//   - rollout: for each item that fits, place it and then greedily the rest
//     of the window together with the last kRolloutHistory arrivals once
//     more, which stand for the arrivals to come (they resemble the ones
//     seen); keep the first step of the rollout that placed the most
//     footprint area (ties as greedy).
// An item that fits nowhere now fits nowhere later (free space only
// shrinks), so it is rejected at once, as online. With K = 1 both rules are
// the online planner, layout for layout (LookaheadTest.OneItemIsTheOnlinePlanner).
//
// Where graspack departs from the literature: the window holds the next K
// arrivals in order, not a buffer the planner fills (Grove); the score that
// compares items is the planner's own objective, and the rollout's value is
// the area a greedy fill of seen items places, not a learned value
// function (Zhao et al. learn one).
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "graspack/packing/online_packer.hpp"

namespace graspack::packing {

enum class LookaheadRule { greedy, rollout };
std::string_view name(LookaheadRule r);

struct Lookahead {
  /// The largest window a run takes: rollout's steps grow with its cube.
  static constexpr std::size_t kMaxWindow = 64;
  /// How many of the latest arrivals a rollout replays as the ones to come
  /// (BR1-BR7, K = 5: 10 gave 91.5 %, 20 91.8 %, 40 and all 91.9 %).
  static constexpr std::size_t kRolloutHistory = 32;
  std::size_t window = 1;  ///< K: the next K arrivals are visible (1: online)
  LookaheadRule rule = LookaheadRule::greedy;
};

/// Packs `items` (in arrival order) into a tray that already holds
/// `tray_state`, choosing each step among the next `la.window` arrivals.
/// The layout's placements are one per item offered, in stream order; its
/// `order` lists the stream positions in the order they were placed. Throws
/// std::invalid_argument when the algorithm is not of the paper's family
/// (its objective is what compares the window's items) or the window is 0
/// or above Lookahead::kMaxWindow.
Layout pack_lookahead(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const PackParameters& params,
                      const Lookahead& la, bool measure_time = false, const std::vector<TrayItem>& tray_state = {});

/// One greedy step outside a stream (the tidy-up's pick order): of `items`,
/// the one the planner of `tray` (a tray_w x tray_h tray, the paper's
/// family) places best now, as pack_lookahead's greedy rule ranks them;
/// nullopt when none fits. Equal items rank by their order in `items`.
struct BestPlacement {
  std::size_t item = 0;
  Placement placement;
};
std::optional<BestPlacement> place_best(const OnlinePacker& tray, Length tray_w, Length tray_h,
                                        const std::vector<ItemBox>& items);

/// The offline reference under any margin policy and jaw-axis rule: the
/// whole stream visible (K = all, greedy), with each of the paper's three
/// objectives; the densest layout (its params name the objective). Under
/// the paper's policy with a fixed jaw axis graspack's offline_global is
/// pack_global_best_fit instead, which also runs the MaxRects rules.
Layout pack_global_greedy(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m);

}  // namespace graspack::packing
