#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "graspack/core/prng.hpp"
#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/layout_io.hpp"
#include "graspack/packing/online_packer.hpp"
// White-box: the zone packer's boxes, written in scalars for speed, against their definition.
#include "../src/packing/src/zone_geometry.hpp"

using namespace graspack::packing;

namespace {
std::vector<Rect> rects(const FreeRegionPacker& p) {
  std::vector<Rect> out;
  for (const auto& r : p.regions()) out.push_back(r.rect);
  return out;
}
}  // namespace

// The paper's Figure 3 situation, worked by hand on a 10 x 6 tray:
//
//   6 +------------------+        box A (4x3) goes to the bottom-left corner;
//     |       r2         |        box B (3x2) into the right region r1 at its
//   3 +-------+--+-------+        bottom-right corner (nearest tray corner).
//     |   A   |r3|  r4   |        Left: r2 = top strip (id 2), r4 = right of
//   2 |       |  +---+---+        B's column above B (id 4), r3 = the column
//     |       |  | B     |        between A and B (id 3).
//   0 +-------+--+-------+        List order: r2, r4 (both touch a tray
//     0       4  7      10        corner), then r3 (9 away from (7,0)... ).
TEST(FreeRegionPacker, PaperFigure3TwoBoxesThreeRegions) {
  FreeRegionPacker p(10, 6, Objective::firstfit);
  const auto a = p.insert(4, 3);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->box, (Rect{0, 0, 4, 3}));
  EXPECT_EQ(rects(p), (std::vector<Rect>{{4, 0, 6, 6}, {0, 3, 10, 3}}));
  EXPECT_EQ(p.regions()[0].corner, Corner::bottom_right);
  EXPECT_EQ(p.regions()[1].corner, Corner::top_left);
  const auto b = p.insert(3, 2);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->box, (Rect{7, 0, 3, 2}));
  EXPECT_EQ(b->region_index, 0);
  EXPECT_EQ(rects(p), (std::vector<Rect>{{0, 3, 10, 3}, {4, 2, 6, 4}, {4, 0, 3, 6}}));
  EXPECT_EQ(p.regions()[0].id, 2u);
  EXPECT_EQ(p.regions()[1].id, 4u);
  EXPECT_EQ(p.regions()[2].id, 3u);
  EXPECT_EQ(p.regions()[2].corner_dist2, 9);
  EXPECT_EQ(p.regions()[2].corner, Corner::bottom_right);
}

// A 4x4 square first (no orientation to choose) leaves r1 = {4,0,6,6} (area
// 36) then r2 = {0,4,10,2} (area 20). A 6x1 box: firstfit takes r1 at 0
// degrees; bestfitVol prefers r2 (leftover 14 < 30); bestfitDist prefers r1:
// leftovers (0,5) < (1,4). (Note bestfitDist would turn a 4x3 first box:
// leftovers (2,7) beat (3,6).)
TEST(FreeRegionPacker, ObjectivesChooseDifferentRegions) {
  auto second = [](Objective o) {
    FreeRegionPacker p(10, 6, o);
    p.insert(4, 4);
    return *p.insert(6, 1);
  };
  const Fit ff = second(Objective::firstfit), vol = second(Objective::bestfitVol), dist = second(Objective::bestfitDist);
  EXPECT_EQ(ff.box, (Rect{4, 0, 6, 1}));  // bottom-right corner of r1
  EXPECT_EQ(ff.region_index, 0);
  EXPECT_FALSE(ff.rotated);
  EXPECT_EQ(vol.box, (Rect{0, 5, 6, 1}));  // top-left corner of r2
  EXPECT_EQ(vol.region_index, 1);
  EXPECT_EQ(dist.box, (Rect{4, 0, 6, 1}));
  EXPECT_EQ(dist.region_index, 0);
  FreeRegionPacker turned(10, 6, Objective::bestfitDist);
  EXPECT_TRUE(turned.insert(4, 3)->rotated);
}

TEST(FreeRegionPacker, RotatesOnlyWhenNeededAndPrefersZeroDegreesOnTies) {
  FreeRegionPacker p(10, 4, Objective::firstfit);
  const auto tall = p.insert(2, 8);  // only fits turned
  ASSERT_TRUE(tall);
  EXPECT_TRUE(tall->rotated);
  EXPECT_EQ(tall->box, (Rect{0, 0, 8, 2}));
  FreeRegionPacker q(10, 10, Objective::bestfitDist);
  const auto sq = q.insert(3, 3);
  EXPECT_FALSE(sq->rotated);
  EXPECT_FALSE(q.insert(11, 1));
  EXPECT_FALSE(q.insert(8, 8));
}

// The packer keeps the paper's sorted list only implicitly (regions stored in
// order of formation). Against the list itself, read before each box and
// searched as the paper says (list order, 0 degrees before 90): the same
// region, the same rotation, the box at that region's corner, and a list
// sorted by corner distance, then age.
TEST(FreeRegionPacker, ChoosesWhatASearchOfTheSortedListChooses) {
  graspack::core::SplitMix64 rng(20261218);
  int boxes = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Length W = 10 + static_cast<Length>(rng.below(40)), H = 10 + static_cast<Length>(rng.below(40));
    for (const Objective o : {Objective::firstfit, Objective::bestfitVol, Objective::bestfitDist})
      for (const SplitRule split : {SplitRule::maximal, SplitRule::guillotine}) {
        FreeRegionPacker p(W, H, o, split);
        for (int k = 0; k < 40; ++k) {
          const Length w = 1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(W / 2)));
          const Length h = 1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(H / 2)));
          const std::vector<FreeRegion> list = p.regions();
          for (std::size_t i = 1; i < list.size(); ++i)
            ASSERT_TRUE(list[i - 1].corner_dist2 < list[i].corner_dist2 ||
                        (list[i - 1].corner_dist2 == list[i].corner_dist2 && list[i - 1].id < list[i].id));
          int want = -1;
          bool want_rot = false;
          std::pair<Area, Area> want_key;
          for (std::size_t i = 0; i < list.size() && !(o == Objective::firstfit && want >= 0); ++i)
            for (int rot = 0; rot < 2; ++rot) {
              const Length bw = rot ? h : w, bh = rot ? w : h;
              if (bw > list[i].rect.w || bh > list[i].rect.h) continue;
              const auto key = fit_key(o, list[i].rect, bw, bh);
              if (want < 0 || key < want_key) want = static_cast<int>(i), want_rot = rot != 0, want_key = key;
              if (o == Objective::firstfit) break;
            }
          const std::optional<Fit> f = p.insert(w, h);
          ASSERT_EQ(f.has_value(), want >= 0) << "trial " << trial << " box " << k;
          if (!f) continue;
          const FreeRegion& r = list[static_cast<std::size_t>(want)];
          EXPECT_EQ(f->region_index, want) << "trial " << trial << " box " << k;
          EXPECT_EQ(f->rotated, want_rot);
          EXPECT_EQ(f->box, box_at_corner(r.rect, r.corner, want_rot ? h : w, want_rot ? w : h));
          if (HasFailure()) return;
          ++boxes;
        }
      }
  }
  EXPECT_GT(boxes, 10000);
}

TEST(FreeRegionPacker, GuillotineKeepsRegionsDisjointAndLargestPieceMaximal) {
  FreeRegionPacker p(10, 6, Objective::firstfit, SplitRule::guillotine);
  p.insert(4, 3);
  // Cut A leaves {4,0,6,6} (36) and {0,3,4,3}; cut B would leave {0,3,10,3} (30) and {4,0,6,3}.
  EXPECT_EQ(rects(p), (std::vector<Rect>{{4, 0, 6, 6}, {0, 3, 4, 3}}));
}

TEST(FreeRegionPacker, PrunesRegionsContainedInOthers) {
  // A full-width box leaves one region; a later box in a corner must not leave
  // a piece contained in another.
  FreeRegionPacker p(10, 10, Objective::firstfit);
  p.insert(10, 4);
  EXPECT_EQ(rects(p), (std::vector<Rect>{{0, 4, 10, 6}}));
  p.insert(2, 2);  // at the top-left corner (nearest tray corner)
  for (const Rect& a : rects(p))
    for (const Rect& b : rects(p))
      if (!(a == b)) {
        EXPECT_FALSE(b.contains(a));
      }
  EXPECT_EQ(rects(p).size(), 2u);
}

TEST(OnlinePacker, MarginsGoOnTheJawSidesAndTheItemSitsInside) {
  PackParameters prm;
  prm.algorithm = Algorithm::named("bestfitDist");
  prm.margins = {8.0, 2.0, 1.0};
  OnlinePacker p(from_mm(100), from_mm(100), prm);
  const auto pl = p.place(from_mm(50), from_mm(30));
  ASSERT_TRUE(pl);
  EXPECT_EQ(pl->jaw_axis, Axis::y);  // across the 30 mm side
  EXPECT_EQ(pl->enlarged, (Rect{0, 0, from_mm(52), from_mm(52)}));
  EXPECT_EQ(pl->item, (Rect{from_mm(1), from_mm(11), from_mm(50), from_mm(30)}));
  // Jaws across the length instead: the margins go on the x sides.
  const auto pl2 = p.place(from_mm(40), from_mm(30), JawsAcross::length);
  ASSERT_TRUE(pl2);
  EXPECT_EQ(pl2->enlarged.w * pl2->enlarged.h, from_mm(62) * from_mm(32));
}

TEST(MarginPolicy, SharedLetsTwoItemsShareTheJawStripBetweenThem) {
  // A 40 x 50 mm tray and two 40 x 10 mm items, jaws across their width
  // (zones 10 mm deep above and below). The paper reserves 30 mm of height
  // per item, so the second does not fit; shared stacks them with one zone
  // strip between them serving both.
  PackParameters prm;
  prm.margins = Margins::of(Gripper{});
  OnlinePacker paper(from_mm(40), from_mm(50), prm);
  EXPECT_TRUE(paper.place(from_mm(40), from_mm(10)));
  EXPECT_FALSE(paper.place(from_mm(40), from_mm(10)));
  prm.margins.policy = MarginPolicy::shared;
  OnlinePacker shared(from_mm(40), from_mm(50), prm);
  const auto a = shared.place(from_mm(40), from_mm(10));
  const auto b = shared.place(from_mm(40), from_mm(10));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->jaw_axis, Axis::y);
  const Length gap = std::max(a->item.y, b->item.y) - std::min(a->item.y1(), b->item.y1());
  EXPECT_EQ(gap, from_mm(10));  // one 10 mm strip, shared
  EXPECT_FALSE(shared.place(from_mm(1), from_mm(1)));  // what is left is zones and walls' strips
}

TEST(MarginPolicy, JawsZonesAreAsLongAsTheJawPlusClearanceAndCentred) {
  Margins m = Margins::of(Gripper{});  // jaw 8, clearance 2, jaw length 20
  m.policy = MarginPolicy::jaws;
  const Rect item{from_mm(100), from_mm(50), from_mm(60), from_mm(15)};
  const Length W = from_mm(587), H = from_mm(233);
  const auto z = jaw_zones(item, Axis::y, m, W, H);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_EQ(z[0], (Rect{from_mm(118), from_mm(40), from_mm(24), from_mm(10)}));
  EXPECT_EQ(z[1], (Rect{from_mm(118), from_mm(65), from_mm(24), from_mm(10)}));
  // A side shorter than the jaw: the zone overhangs it equally on both ends.
  const auto zx = jaw_zones(item, Axis::x, m, W, H);
  EXPECT_EQ(zx[0], (Rect{from_mm(90), from_mm(45.5), from_mm(10), from_mm(24)}));
  EXPECT_EQ(enlarge(item, Axis::x, m), (Rect{from_mm(90), from_mm(45.5), from_mm(80), from_mm(24)}));
  m.policy = MarginPolicy::shared;
  EXPECT_EQ(jaw_zones(item, Axis::y, m, W, H)[1], (Rect{from_mm(100), from_mm(65), from_mm(60), from_mm(10)}));
}

TEST(MarginPolicy, JawsOuterZonesSitAtTheSidesEndNearerAWall) {
  Margins m = Margins::of(Gripper{});  // zones 24 mm long, 10 mm deep
  m.policy = MarginPolicy::jaws_outer;
  const Length W = from_mm(300), H = from_mm(200);
  // Centre left of the tray's centre line (x = 150): the zones at the left end.
  const Rect left{from_mm(100), from_mm(50), from_mm(60), from_mm(15)};
  EXPECT_EQ(jaw_zones(left, Axis::y, m, W, H)[0], (Rect{from_mm(100), from_mm(40), from_mm(24), from_mm(10)}));
  // On or right of it: at the right end.
  const Rect right{from_mm(120), from_mm(50), from_mm(60), from_mm(15)};
  EXPECT_EQ(jaw_zones(right, Axis::y, m, W, H)[1], (Rect{from_mm(156), from_mm(65), from_mm(24), from_mm(10)}));
  // Along y the same rule with the line y = 100; a 15 mm side keeps its zone centred.
  const Rect upper{from_mm(10), from_mm(90), from_mm(15), from_mm(60)};
  EXPECT_EQ(jaw_zones(upper, Axis::x, m, W, H)[0], (Rect{from_mm(0), from_mm(126), from_mm(10), from_mm(24)}));
  EXPECT_EQ(jaw_zones(upper, Axis::y, m, W, H)[0], (Rect{from_mm(5.5), from_mm(80), from_mm(24), from_mm(10)}));
  // Where on the side the zones sit does not change what the item reserves.
  m.policy = MarginPolicy::jaws;
  const Rect reserved = enlarge(right, Axis::y, m);
  m.policy = MarginPolicy::jaws_outer;
  EXPECT_EQ(enlarge(right, Axis::y, m), reserved);
}

TEST(MarginPolicy, ThePackersBoxesAreTheZonesBoundingBoxesWhereverTheItemIs) {
  // What the zone packer reserves (the enlarged box) and needs free in one
  // region (the column) follow from the public zones: the enlarged box
  // bounds the safety zone and the guarded zones, and the column is their
  // span across the jaw side, as wide as both the zones and the safety zone
  // reach along it. Sides shorter and longer than the jaw, zones at either
  // end (jaws_outer), with and without a safety margin.
  graspack::core::SplitMix64 rng(20261222);
  const Length W = from_mm(587), H = from_mm(233);
  const auto bbox = [](const Rect& a, const Rect& b) { return graspack::packing::detail::bounding_box(a, b); };
  int checked = 0;
  for (const MarginPolicy policy : {MarginPolicy::shared, MarginPolicy::jaws, MarginPolicy::jaws_outer})
    for (const double safety : {0.0, 3.0})
      for (int k = 0; k < 400; ++k) {
        Margins m = Margins::of(Gripper{});
        m.policy = policy, m.safety_mm = safety;
        const graspack::packing::detail::ZoneGeometry g(m, W, H);
        const Length w = from_mm(1 + static_cast<double>(rng.below(120))), h = from_mm(1 + static_cast<double>(rng.below(120)));
        const Rect item{from_mm(static_cast<double>(rng.below(450))), from_mm(static_cast<double>(rng.below(100))), w, h};
        for (const Axis axis : {Axis::x, Axis::y}) {
          Rect enlarged, column, column_at_end;
          g.boxes(Rect{0, 0, w, h}, axis, enlarged, column, column_at_end);
          const auto zones = jaw_zones(item, axis, m, W, H);
          ASSERT_EQ(zones.size(), 2u);
          const Rect safe = safety_zone(item, m);
          const Rect g0 = safety_zone(zones[0], m), g1 = safety_zone(zones[1], m);
          const Rect span = bbox(g0, g1);
          Rect want_column = span;
          if (axis == Axis::y) {
            want_column.x = std::max(span.x, safe.x);
            want_column.w = std::min(span.x1(), safe.x1()) - want_column.x;
          } else {
            want_column.y = std::max(span.y, safe.y);
            want_column.h = std::min(span.y1(), safe.y1()) - want_column.y;
          }
          const auto at_item = [&](const Rect& rel) { return Rect{item.x + rel.x, item.y + rel.y, rel.w, rel.h}; };
          EXPECT_EQ(at_item(enlarged), bbox(safe, span));
          EXPECT_EQ(at_item(enlarged), enlarge(item, axis, m));
          const bool at_start = g.zone_start(item, axis == Axis::y) == 0 || column == column_at_end;
          EXPECT_EQ(at_item(at_start ? column : column_at_end), want_column);
          const auto size = g.column_size(w, h, axis);
          EXPECT_EQ(size[0], want_column.w);
          EXPECT_EQ(size[1], want_column.h);
          ++checked;
        }
      }
  EXPECT_EQ(checked, 2 * 3 * 2 * 400);
}

TEST(MarginPolicy, FreeJawAxisTurnsTheZonesWhereTheyFit) {
  // A 50 x 30 mm item in a 70 x 30 mm tray: jaws across the 30 mm width
  // need 50 mm of height, so it fits only with the jaws across its 50 mm
  // length (50 + 2 x 2 clearance <= the 110 mm opening), zones left and right.
  PackParameters prm;
  prm.margins = Margins::of(Gripper{});
  prm.margins.free_jaw_axis = true;
  OnlinePacker p(from_mm(70), from_mm(30), prm);
  const auto pl = p.place(from_mm(50), from_mm(30));
  ASSERT_TRUE(pl);
  EXPECT_EQ(pl->jaw_axis, Axis::x);
  EXPECT_EQ(pl->item, (Rect{from_mm(10), 0, from_mm(50), from_mm(30)}));
  prm.margins.free_jaw_axis = false;
  EXPECT_FALSE(OnlinePacker(from_mm(70), from_mm(30), prm).place(from_mm(50), from_mm(30)));
  prm.margins.free_jaw_axis = true;
  prm.margins.max_opening_mm = 53;  // 50 + 2 x 2 no longer fits the opening
  EXPECT_FALSE(OnlinePacker(from_mm(70), from_mm(30), prm).place(from_mm(50), from_mm(30)));
}

TEST(MarginPolicy, AnItemTurnedAwayWithOneJawAxisIsStillJudgedWithTheOther) {
  // The zone packer turns an item like one it turned away since the tray
  // last changed away at once; the jaws asked for are part of the item. In a
  // 70 x 30 mm tray a 50 x 30 mm item fits only with the jaws across its
  // length (zones left and right: 10 + 50 + 10 mm).
  PackParameters prm;
  prm.margins = Margins::of(Gripper{});
  prm.margins.policy = MarginPolicy::shared;
  OnlinePacker p(from_mm(70), from_mm(30), prm);
  EXPECT_FALSE(p.place(from_mm(50), from_mm(30), JawsAcross::width));
  EXPECT_FALSE(p.place(from_mm(50), from_mm(30), JawsAcross::width));
  const auto pl = p.place(from_mm(50), from_mm(30), JawsAcross::length);
  ASSERT_TRUE(pl);
  EXPECT_EQ(pl->jaw_axis, Axis::x);
  EXPECT_EQ(pl->item, (Rect{from_mm(10), 0, from_mm(50), from_mm(30)}));
}

TEST(MarginPolicy, BaselinesAndTheGuillotineSplitRefuseTheNewPolicies) {
  PackParameters prm;
  prm.margins = Margins::of(Gripper{});
  prm.margins.policy = MarginPolicy::shared;
  prm.algorithm = Algorithm::named("maxrects_bssf");
  EXPECT_THROW(OnlinePacker(from_mm(100), from_mm(100), prm), std::invalid_argument);
  prm.algorithm = Algorithm::named("firstfit");
  prm.split = SplitRule::guillotine;
  EXPECT_THROW(OnlinePacker(from_mm(100), from_mm(100), prm), std::invalid_argument);
  prm.split = SplitRule::maximal;
  EXPECT_NO_THROW(OnlinePacker(from_mm(100), from_mm(100), prm));
}

TEST(OnlinePacker, DensityCountsRealFootprintsNotMargins) {
  PackParameters prm;
  prm.margins = {5.0, 0.0, 0.0};
  const Layout l = pack_stream(from_mm(100), from_mm(100), {{from_mm(50), from_mm(40)}}, prm, false);
  EXPECT_DOUBLE_EQ(l.density(), 0.2);
  EXPECT_DOUBLE_EQ(l.enlarged_density(), 0.25);
}

TEST(OnlinePacker, StopAtFirstRejectEndsTheStream) {
  PackParameters prm;
  prm.algorithm = Algorithm::named("firstfit");
  const std::vector<ItemBox> items = {{6, 6}, {6, 6}, {2, 2}};
  EXPECT_EQ(pack_stream(10, 10, items, prm, false).placed(), 2u);
  prm.stop_at_first_reject = true;
  const Layout l = pack_stream(10, 10, items, prm, false);
  EXPECT_EQ(l.offered, 2u);
  EXPECT_EQ(l.placed(), 1u);
}

namespace {
// Checks a layout with plain integer geometry on a unit grid (small trays only).
void check_layout(const Layout& l, const std::string& what) {
  const Length W = l.tray_w, H = l.tray_h;
  std::vector<int> occ(static_cast<std::size_t>(W * H), 0);
  std::vector<Rect> boxes;
  for (const auto& p : l.placements) {
    if (!p) continue;
    ASSERT_TRUE(p->enlarged.contains(p->item)) << what;
    ASSERT_TRUE((Rect{0, 0, W, H}).contains(p->enlarged)) << what << " box outside the tray";
    for (const Rect& b : boxes) ASSERT_FALSE(b.overlaps(p->enlarged)) << what << " overlapping boxes";
    boxes.push_back(p->enlarged);
    for (Length y = p->enlarged.y; y < p->enlarged.y1(); ++y)
      for (Length x = p->enlarged.x; x < p->enlarged.x1(); ++x) occ[static_cast<std::size_t>(y * W + x)] = 1;
  }
  if (!l.has_free_regions) return;
  std::vector<int> cover(occ.size(), 0);
  const auto is_free = [&](Length x0, Length y0, Length x1, Length y1) {
    if (x0 < 0 || y0 < 0 || x1 > W || y1 > H) return false;
    for (Length y = y0; y < y1; ++y)
      for (Length x = x0; x < x1; ++x)
        if (occ[static_cast<std::size_t>(y * W + x)]) return false;
    return true;
  };
  // Maximal free rectangles are what the registry says the algorithm keeps
  // (its split rule, or the one it always uses), never a name.
  const auto& info = l.params.algorithm.info();
  const bool maximal = info.takes_split_rule ? l.params.split == SplitRule::maximal : info.split_label == "maximal";
  for (const Rect& f : l.free_regions) {
    ASSERT_FALSE(f.empty()) << what;
    ASSERT_TRUE(is_free(f.x, f.y, f.x1(), f.y1())) << what << " free region overlaps a box or leaves the tray";
    for (const Rect& b : boxes) ASSERT_FALSE(f.overlaps(b)) << what;
    for (Length y = f.y; y < f.y1(); ++y)
      for (Length x = f.x; x < f.x1(); ++x) cover[static_cast<std::size_t>(y * W + x)] += 1;
    if (maximal) {
      ASSERT_FALSE(is_free(f.x - 1, f.y, f.x1(), f.y1())) << what << " region not maximal to the left";
      ASSERT_FALSE(is_free(f.x, f.y, f.x1() + 1, f.y1())) << what << " region not maximal to the right";
      ASSERT_FALSE(is_free(f.x, f.y - 1, f.x1(), f.y1())) << what << " region not maximal below";
      ASSERT_FALSE(is_free(f.x, f.y, f.x1(), f.y1() + 1)) << what << " region not maximal above";
    }
  }
  // Free space is neither lost nor invented (guillotine rules: exactly once).
  for (std::size_t i = 0; i < occ.size(); ++i) {
    if (occ[i]) continue;
    if (maximal)
      ASSERT_GE(cover[i], 1) << what << " free cell " << i << " in no free region";
    else
      ASSERT_EQ(cover[i], 1) << what << " free cell " << i;
  }
}
}  // namespace

TEST(OnlinePacker, RandomStreamsNeverOverlapAndFreeRegionsStayMaximal) {
  graspack::core::SplitMix64 rng(20261213);
  int layouts = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Length W = 8 + static_cast<Length>(rng.below(25)), H = 8 + static_cast<Length>(rng.below(25));
    std::vector<ItemBox> items(5 + rng.below(40));
    for (auto& it : items) {
      it.length = 1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(W / 2)));
      it.width = 1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(H / 2)));
    }
    for (Algorithm a : all_algorithms()) {
      for (SplitRule s : {SplitRule::maximal, SplitRule::guillotine}) {
        if (s == SplitRule::guillotine && !a.info().takes_split_rule) continue;
        for (const Margins& m : {Margins{}, Margins{0.001, 0.0, 0.0}, Margins{0.001, 0.001, 0.001}}) {
          PackParameters prm;
          prm.algorithm = a;
          prm.split = s;
          prm.margins = m;
          const Layout l = pack_stream(W, H, items, prm, false);
          check_layout(l, std::string(name(a)) + "/" + std::string(name(s)) + " trial " + std::to_string(trial));
          if (HasFatalFailure()) return;
          ++layouts;
        }
      }
    }
  }
  int variants = 0;  // (algorithm, split) pairs, from the registry
  for (Algorithm a : all_algorithms()) variants += a.info().takes_split_rule ? 2 : 1;
  EXPECT_EQ(layouts, 1500 * variants * 3);
}

TEST(LayoutIo, MillimetresRoundTripExactly) {
  for (Length v : {Length{0}, Length{1}, Length{12345}, Length{-2500}, Length{587000}, Length{999}})
    EXPECT_EQ(parse_mm_exact(format_mm(v)), v);
  EXPECT_EQ(format_mm(12500), "12.5");
  EXPECT_EQ(format_mm(3000), "3");
  EXPECT_THROW(parse_mm_exact("1.2345"), std::invalid_argument);
  EXPECT_THROW(parse_mm_exact("nan"), std::invalid_argument);
  EXPECT_THROW(parse_mm_exact("1e3"), std::invalid_argument);
  EXPECT_THROW(parse_mm_exact("1."), std::invalid_argument);
}

namespace {
/// A random stream of boxes that fit a 300 x 200 mm tray.
std::vector<ItemBox> random_items(graspack::core::SplitMix64& rng, std::size_t n) {
  std::vector<ItemBox> items(n);
  for (auto& it : items) {
    it.length = from_mm(10) + static_cast<Length>(rng.below(static_cast<std::uint64_t>(from_mm(90))));
    it.width = from_mm(10) + static_cast<Length>(rng.below(static_cast<std::uint64_t>(from_mm(60))));
  }
  return items;
}
}  // namespace

TEST(PartlyFilledTray, PackingInTwoHalvesThroughASavedTraceEqualsOneGo) {
  graspack::core::SplitMix64 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<ItemBox> items = random_items(rng, 40);
    const std::size_t half = 5 + rng.below(30);
    for (const Algorithm alg : builtin_algorithms())  // every one that says it can start from a partly filled tray
      for (MarginPolicy policy : {MarginPolicy::paper, MarginPolicy::shared, MarginPolicy::jaws, MarginPolicy::jaws_outer}) {
        if (!alg.info().can_occupy || (policy != MarginPolicy::paper && !alg.info().takes_policies)) continue;
        const std::string a(alg.name());
        PackParameters prm;
        prm.algorithm = alg;
        prm.margins = Margins::of(Gripper{});
        prm.margins.policy = policy;
        prm.margins.free_jaw_axis = policy == MarginPolicy::jaws || policy == MarginPolicy::jaws_outer;
        const Length W = from_mm(300), H = from_mm(200);
        const Layout whole = pack_stream(W, H, items, prm, false);
        const Layout first = pack_stream(W, H, {items.begin(), items.begin() + static_cast<long>(half)}, prm, false);
        // The tray state as a user saves it: the first half's trace, read back.
        std::string trace = trace_header();
        append_trace(trace, LayoutKey{"s", 1, 0, a, "maximal", prm.margins}, first);
        const auto stored = read_layouts(graspack::io::TextFile::from_string("state.csv", trace), std::nullopt);
        ASSERT_EQ(stored.size(), 1u);
        ASSERT_EQ(stored[0].margins, prm.margins);
        std::vector<TrayItem> state;
        for (const auto& row : stored[0].rows) state.push_back({row.placement.item, row.placement.jaw_axis});
        const Layout second = pack_stream(W, H, {items.begin() + static_cast<long>(half), items.end()}, prm, false, state);
        for (std::size_t i = half; i < items.size(); ++i) {
          const auto& w = whole.placements[i];
          const auto& s = second.placements[i - half];
          ASSERT_EQ(w.has_value(), s.has_value()) << a << " trial " << trial << " item " << i;
          if (!w) continue;
          EXPECT_EQ(w->item, s->item) << a << " " << name(policy) << " trial " << trial << " item " << i;
          EXPECT_EQ(w->jaw_axis, s->jaw_axis);
          EXPECT_EQ(w->region_index, s->region_index);
          EXPECT_EQ(w->free_regions, s->free_regions);
        }
        EXPECT_EQ(whole.free_regions, second.free_regions);
        EXPECT_DOUBLE_EQ(whole.density(), second.density());
      }
  }
}

TEST(PartlyFilledTray, OccupyingOnTopOfAnItemNamesBoth) {
  PackParameters prm;
  OnlinePacker p(from_mm(100), from_mm(100), prm);
  p.occupy({Rect{0, 0, from_mm(40), from_mm(30)}, Axis::y});
  try {
    p.occupy({Rect{from_mm(39), from_mm(10), from_mm(20), from_mm(20)}, Axis::y});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "tray item 1 (20 x 20 mm at 39, 10) overlaps tray item 0 (40 x 30 mm at 0, 0)");
  }
  EXPECT_THROW(p.occupy({Rect{from_mm(90), 0, from_mm(20), from_mm(20)}, Axis::y}), std::invalid_argument);  // past the wall
  prm.algorithm = Algorithm::named("skyline_bl");
  OnlinePacker sky(from_mm(100), from_mm(100), prm);
  EXPECT_THROW(sky.occupy({Rect{0, 0, from_mm(10), from_mm(10)}, Axis::y}), std::invalid_argument);
}

TEST(PartlyFilledTray, MovingAnItemWhereItLandedFreesWhereItWasPlanned) {
  for (MarginPolicy policy : {MarginPolicy::paper, MarginPolicy::shared}) {
    PackParameters prm;
    prm.margins = Margins::of(Gripper{});
    prm.margins.policy = policy;
    OnlinePacker p(from_mm(200), from_mm(100), prm);
    const auto a = p.place(from_mm(60), from_mm(40));
    ASSERT_TRUE(a);
    // It landed 7 mm further right than planned.
    const TrayItem landed{Rect{a->item.x + from_mm(7), a->item.y, a->item.w, a->item.h}, a->jaw_axis};
    p.move(0, landed);
    OnlinePacker expected(from_mm(200), from_mm(100), prm);
    expected.occupy(landed);
    EXPECT_EQ(p.free_regions(), expected.free_regions());
    ASSERT_EQ(p.tray_items().size(), 1u);
    EXPECT_EQ(p.tray_items()[0], landed);
    const auto b = p.place(from_mm(60), from_mm(40));
    ASSERT_TRUE(b);
    EXPECT_FALSE(b->item.overlaps(landed.item));
  }
}

// Exact ties: a 10 x 10 box in the corner of a 100 x 100 tray leaves two
// maximal rectangles, 90 x 100 and 100 x 90, which every rule scores alike
// for a second 10 x 10 box (Guillotine's split leaves two unequal ones). List
// order always takes the older one; a tie seed takes either, the same one for
// the same seed.
TEST(TieSeed, ExactTiesFollowTheSeedNotTheList) {
  int varied = 0;
  for (const Algorithm alg : builtin_algorithms()) {
    // Two equal boxes in an empty square tray: a tie for the rules that keep
    // free rectangles (Skyline and Guillotine rank them otherwise).
    if (!alg.info().breaks_ties || !alg.info().can_occupy) continue;
    const std::string a(alg.name());
    const auto second_box = [&](std::uint64_t seed) {
      PackParameters p;
      p.algorithm = alg;
      p.tie_seed = seed;
      OnlinePacker packer(100, 100, p);
      EXPECT_TRUE(packer.place(10, 10).has_value());
      const auto b = packer.place(10, 10);
      EXPECT_TRUE(b.has_value());
      return b ? b->item : Rect{};
    };
    const Rect list_order = second_box(0);
    std::vector<Rect> seen;
    for (std::uint64_t seed = 1; seed <= 32; ++seed) {
      const Rect r = second_box(seed);
      EXPECT_EQ(r, second_box(seed)) << a << " seed " << seed;
      if (std::find(seen.begin(), seen.end(), r) == seen.end()) seen.push_back(r);
    }
    // The paper's corner rule ties the second box's two corners exactly;
    // MaxRects' bottom-left rule has no tie here (Validator's random streams
    // hold every tie-breaking algorithm to its seeds).
    if (alg.info().takes_policies) {
      EXPECT_GE(seen.size(), 2u) << a << ": the seeds never left list order";
    }
    if (seen.size() > 1) ++varied;
    EXPECT_NE(std::find(seen.begin(), seen.end(), list_order), seen.end()) << a;
  }
  EXPECT_GE(varied, 5);
}

// Shelf first fit ranks every candidate (lowest shelf, then orientation): no tie.
TEST(TieSeed, ShelfFirstFitHasNoTies) {
  graspack::core::SplitMix64 rng(5);
  std::vector<ItemBox> items(40);
  for (auto& it : items) it = {static_cast<Length>(5 + rng.below(20)), static_cast<Length>(5 + rng.below(20))};
  PackParameters p;
  p.algorithm = Algorithm::named("shelf_ff");
  const Layout base = pack_stream(120, 90, items, p, false);
  p.tie_seed = 7;
  const Layout seeded = pack_stream(120, 90, items, p, false);
  ASSERT_EQ(base.placements.size(), seeded.placements.size());
  for (std::size_t i = 0; i < base.placements.size(); ++i) {
    ASSERT_EQ(base.placements[i].has_value(), seeded.placements[i].has_value());
    if (base.placements[i]) {
      EXPECT_EQ(base.placements[i]->item, seeded.placements[i]->item);
    }
  }
}
