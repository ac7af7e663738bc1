// The bar relaxation of the 2D knapsack as an arc-flow integer program
// (knapsack_bound.hpp), solved with GLPK. GLPK stays in this file.
#include "graspack/packing/knapsack_bound.hpp"

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace graspack::packing {

std::string_view name(BoundStatus s) {
  switch (s) {
    case BoundStatus::optimal: return "optimal";
    case BoundStatus::bound: return "bound";
    case BoundStatus::time_out: return "time-out";
  }
  return "?";
}

namespace {

/// One item size in one rotation: its enlarged box as placed in the tray.
struct Piece {
  Length w = 0, h = 0;   ///< along the tray's length / width
  std::size_t size = 0;  ///< index of the item size (its value and count)
};

struct Solution {
  double bound = 0, lp = 0;
  bool limited = false;
  std::int64_t nodes = 0;
};

struct Limits {
  int node_limit;
  std::chrono::steady_clock::time_point deadline;
  bool hit = false;
  double best_node_bound = 0;  ///< max over active nodes' LP bounds, last seen
  bool have_node_bound = false;
  std::int64_t nodes = 0;
};

void on_search(glp_tree* tree, void* info) {
  auto* lim = static_cast<Limits*>(info);
  if (glp_ios_reason(tree) != GLP_ISELECT) return;
  // Before each node selection the active nodes hold every solution not yet
  // ruled out, so the best of their LP bounds bounds the remaining search.
  if (const int best = glp_ios_best_node(tree); best != 0) {
    lim->best_node_bound = glp_ios_node_bound(tree, best);
    lim->have_node_bound = true;
  }
  int active = 0, current = 0, total = 0;
  glp_ios_tree_size(tree, &active, &current, &total);
  lim->nodes = total;
  if (total >= lim->node_limit || std::chrono::steady_clock::now() >= lim->deadline) {
    lim->hit = true;
    glp_ios_terminate(tree);
  }
}

/// Frees the thread's GLPK problem and environment on every path out (the
/// environment is per thread; freeing it keeps worker threads leak-free).
struct GlpkProblem {
  glp_prob* p = glp_create_prob();
  GlpkProblem() = default;
  GlpkProblem(const GlpkProblem&) = delete;
  GlpkProblem& operator=(const GlpkProblem&) = delete;
  ~GlpkProblem() {
    glp_delete_prob(p);
    glp_free_env();
  }
};

/// Builds the program row by row and column by column; GLPK takes the
/// matrix in one piece at the end.
class Model {
 public:
  explicit Model(glp_prob* lp) : lp_(lp) {}
  int add_row(int type, double lo, double hi) {
    glp_add_rows(lp_, 1);
    const int r = glp_get_num_rows(lp_);
    glp_set_row_bnds(lp_, r, type, lo, hi);
    return r;
  }
  int add_col(int type, double lo, double hi, double objective) {
    glp_add_cols(lp_, 1);
    const int c = glp_get_num_cols(lp_);
    glp_set_col_bnds(lp_, c, type, lo, hi);
    glp_set_obj_coef(lp_, c, objective);
    return c;
  }
  void set(int row, int col, double v) {
    ia_.push_back(row);
    ja_.push_back(col);
    ar_.push_back(v);
  }
  void load() { glp_load_matrix(lp_, static_cast<int>(ia_.size()) - 1, ia_.data(), ja_.data(), ar_.data()); }

 private:
  glp_prob* lp_;
  std::vector<int> ia_{0}, ja_{0};
  std::vector<double> ar_{0.0};
};

/// One strip system: strips of `length` side by side across `thickness`,
/// each piece `along` long in a strip and `across` strips thick. Adds the
/// flow network and ties each piece's flow to its count column x[j].
void add_strips(Model& model, Length length, Length thickness, const std::vector<Length>& along,
                const std::vector<Length>& across, const std::vector<int>& x, int max_units) {
  // Unit: the gcd of the lengths, or coarser (rounding down loosens only).
  Length unit = length, shortest = length;
  for (const Length a : along) {
    unit = std::gcd(unit, a);
    shortest = std::min(shortest, a);
  }
  if (length / unit > max_units) unit = std::min(shortest, (length + max_units - 1) / max_units);
  const auto units = static_cast<std::size_t>(length / unit);
  std::vector<std::size_t> step(along.size());
  for (std::size_t j = 0; j < along.size(); ++j) step[j] = static_cast<std::size_t>(along[j] / unit);

  // Any strip can be reordered by decreasing piece length, so an arc of
  // length s starts only at nodes reachable with pieces no shorter than s
  // (Valerio de Carvalho's reduction: fewer arcs, the same relaxation).
  std::vector<std::size_t> order(along.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return step[a] > step[b]; });
  std::vector<char> reach(units + 1, 0);  // reachable with the pieces taken so far
  reach[0] = 1;
  std::vector<std::vector<char>> starts(along.size());
  for (const std::size_t j : order) {
    for (std::size_t u = 0; u + step[j] <= units; ++u)
      if (reach[u]) reach[u + step[j]] = 1;
    starts[j] = reach;
  }

  // Flow in units of the tray's thickness: at most 1 leaves node 0; at an
  // inner node no more leaves than arrives (the rest of the strip is waste).
  const int source = model.add_row(GLP_UP, 0.0, 1.0);
  std::vector<int> node_row(units + 1, 0);
  for (std::size_t u = 1; u < units; ++u)
    if (reach[u]) node_row[u] = model.add_row(GLP_LO, 0.0, 0.0);
  std::vector<int> piece_row(along.size());
  for (std::size_t j = 0; j < along.size(); ++j) {
    piece_row[j] = model.add_row(GLP_LO, 0.0, 0.0);  // arcs' flow - across x_j >= 0
    model.set(piece_row[j], x[j], -static_cast<double>(across[j]) / static_cast<double>(thickness));
  }
  for (std::size_t u = 0; u < units; ++u) {
    if (!reach[u]) continue;
    for (std::size_t j = 0; j < along.size(); ++j) {
      const std::size_t v = u + step[j];
      if (v > units || !starts[j][u]) continue;
      const int c = model.add_col(GLP_LO, 0.0, 0.0, 0.0);
      model.set(u == 0 ? source : node_row[u], c, u == 0 ? 1.0 : -1.0);
      if (v < units) model.set(node_row[v], c, 1.0);
      model.set(piece_row[j], c, 1.0);
    }
  }
}

/// Both strip systems over one set of count columns: a layout is feasible
/// for each, with the same counts.
Solution solve(Length tray_w, Length tray_h, const std::vector<Piece>& pieces, const std::vector<double>& value,
               const std::vector<int>& count, const BoundParameters& params) {
  Solution out;
  if (pieces.empty()) return out;
  GlpkProblem holder;
  glp_prob* lp = holder.p;
  glp_set_obj_dir(lp, GLP_MAX);
  Model model(lp);
  std::vector<int> size_row(value.size());
  for (std::size_t t = 0; t < value.size(); ++t) size_row[t] = model.add_row(GLP_UP, 0.0, count[t]);
  std::vector<int> x(pieces.size());
  std::vector<Length> ws, hs;
  for (std::size_t j = 0; j < pieces.size(); ++j) {
    x[j] = model.add_col(GLP_DB, 0.0, count[pieces[j].size], value[pieces[j].size]);
    model.set(size_row[pieces[j].size], x[j], 1.0);
    ws.push_back(pieces[j].w);
    hs.push_back(pieces[j].h);
  }
  add_strips(model, tray_w, tray_h, ws, hs, x, params.max_units);
  add_strips(model, tray_h, tray_w, hs, ws, x, params.max_units);
  model.load();

  glp_smcp sm;
  glp_init_smcp(&sm);
  sm.msg_lev = GLP_MSG_OFF;
  if (glp_simplex(lp, &sm) != 0 || glp_get_status(lp) != GLP_OPT)
    throw std::runtime_error("knapsack bound: GLPK could not solve the linear relaxation");
  out.lp = glp_get_obj_val(lp);

  for (const int c : x) glp_set_col_kind(lp, c, GLP_IV);
  // The node budget shrinks with the model (node LPs cost about its size), so
  // the work is bounded and the same on every machine.
  const double columns = glp_get_num_cols(lp);
  const int nodes = static_cast<int>(std::clamp(params.node_work / columns, 1.0, static_cast<double>(params.node_limit)));
  Limits lim{nodes,
             std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(params.time_limit_s))};
  glp_iocp io;
  glp_init_iocp(&io);
  io.msg_lev = GLP_MSG_OFF;
  io.cb_func = on_search;
  io.cb_info = &lim;
  const int rc = glp_intopt(lp, &io);
  out.nodes = lim.nodes;
  if (rc == 0 && glp_mip_status(lp) == GLP_OPT && !lim.hit) {
    out.bound = glp_mip_obj_val(lp);
  } else {
    // Stopped early: the incumbent or the best open node, whichever is
    // larger, bounds the optimum; never above the root LP.
    out.limited = true;
    double b = out.lp;
    if (lim.have_node_bound) {
      const double incumbent = glp_mip_status(lp) == GLP_FEAS ? glp_mip_obj_val(lp) : 0.0;
      b = std::min(b, std::max(incumbent, lim.best_node_bound));
    }
    out.bound = b;
  }
  return out;
}

}  // namespace

KnapsackBound knapsack_bound(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m,
                             const BoundParameters& params) {
  if (!m.empty() && (m.policy != MarginPolicy::paper || m.free_jaw_axis))
    throw std::invalid_argument("the knapsack bound holds for the paper's margin policy with a fixed jaw axis");
  if (params.node_limit < 1 || !(params.node_work > 0) || !(params.time_limit_s > 0) || params.max_units < 2)
    throw std::invalid_argument("knapsack bound: the node limit, node work, time limit and unit count must be positive");
  const double tray = static_cast<double>(tray_w) * static_cast<double>(tray_h);

  // Item sizes with their counts, in first-seen order; each size gives up to
  // two pieces (its rotations).
  std::map<std::pair<Length, Length>, std::size_t> index;
  std::vector<std::pair<Length, Length>> sizes;
  std::vector<int> count;
  for (const ItemBox& it : items) {
    const auto key = std::make_pair(it.length, it.width);
    auto [pos, fresh] = index.try_emplace(key, sizes.size());
    if (fresh) {
      sizes.push_back(key);
      count.push_back(0);
    }
    ++count[pos->second];
  }
  std::vector<double> value(sizes.size());
  std::vector<Piece> pieces;
  for (std::size_t t = 0; t < sizes.size(); ++t) {
    const auto [l, w] = sizes[t];
    value[t] = static_cast<double>(l) * static_cast<double>(w) / tray;
    const Axis jaw_axis = default_jaw_axis(l, w);
    const Rect e = enlarge(Rect{0, 0, l, w}, jaw_axis, m);
    if (e.w <= tray_w && e.h <= tray_h) pieces.push_back({e.w, e.h, t});
    if (e.w != e.h && e.h <= tray_w && e.w <= tray_h) pieces.push_back({e.h, e.w, t});
  }

  const Solution sol = solve(tray_w, tray_h, pieces, value, count, params);
  KnapsackBound out;
  out.density = std::min(1.0, sol.bound);
  out.lp_density = std::min(1.0, sol.lp);
  out.nodes = sol.nodes;
  out.layout_density = pack_global_best_fit(tray_w, tray_h, items, m).density();
  // A layout that reaches the bound proves it optimal; the bound's doubles
  // carry rounding, half a square micrometre of it forgiven.
  if (out.layout_density * tray >= out.density * tray - 0.5) out.status = BoundStatus::optimal;
  else if (sol.limited) out.status = BoundStatus::time_out;
  else out.status = BoundStatus::bound;
  return out;
}

}  // namespace graspack::packing
