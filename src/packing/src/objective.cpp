#include "graspack/packing/objective.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graspack::packing {

Score::Score(std::initializer_list<double> v) : size(v.size()) {
  if (v.size() < 1 || v.size() > kMaxKeys)
    throw std::invalid_argument(fmt::format("a score has 1 to {} numbers, not {}", kMaxKeys, v.size()));
  std::copy(v.begin(), v.end(), keys.begin());
}

std::vector<Rect> TrayView::zones(std::size_t k) const {
  if (k >= items.size() || margins == nullptr) return {};
  return jaw_zones(items[k].item, items[k].jaw_axis, *margins, width, height);
}

PlacementCandidate candidate_at(const Rect& region, Corner corner, Area corner_dist2, Length bw, Length bh, bool rotated,
                                const PlacementContext* context, const TrayView& view) {
  PlacementCandidate c;
  c.region = region;
  c.box = box_at_corner(region, corner, bw, bh);
  c.rotated = rotated;
  c.corner = corner;
  c.corner_dist2 = corner_dist2;
  c.tray = &view;
  if (context == nullptr) {
    c.footprint = c.box;
    c.jaw_axis = default_jaw_axis(rotated ? bh : bw, rotated ? bw : bh) == Axis::y ? (rotated ? Axis::x : Axis::y)
                                                                                 : (rotated ? Axis::y : Axis::x);
    return c;
  }
  // Turned, the item's x margins lie along y.
  const Length mx = rotated ? context->margin_y : context->margin_x, my = rotated ? context->margin_x : context->margin_y;
  c.footprint = Rect{c.box.x + mx, c.box.y + my, c.box.w - 2 * mx, c.box.h - 2 * my};
  c.jaw_axis = rotated ? (context->jaw_axis == Axis::y ? Axis::x : Axis::y) : context->jaw_axis;
  return c;
}

namespace {

class FunctionObjective final : public ObjectiveFunction {
 public:
  FunctionObjective(std::function<Score(const PlacementCandidate&)> f, std::size_t keys) : f_(std::move(f)), keys_(keys) {}
  [[nodiscard]] Score score(const PlacementCandidate& c) const override { return f_(c); }
  [[nodiscard]] std::size_t keys() const override { return keys_; }

 private:
  std::function<Score(const PlacementCandidate&)> f_;
  std::size_t keys_;
};

// The paper's objectives on the candidate's region and box, as fit_key
// ranks them (bestfitDist: the smaller leftover, then the larger).
class BuiltinObjective final : public ObjectiveFunction {
 public:
  explicit BuiltinObjective(Objective o) : o_(o) {}
  [[nodiscard]] Score score(const PlacementCandidate& c) const override {
    // Under the policies beyond the paper's the zones are not the item's
    // alone (they may lie on neighbours' zones): the fit that counts is the
    // footprint's, as the zone packer's scans measure it.
    const bool own_zones = c.tray == nullptr || c.tray->margins == nullptr || c.tray->margins->policy == MarginPolicy::paper;
    const Rect& measured = own_zones ? c.box : c.footprint;
    const auto [a, b] = fit_key(o_, c.region, measured.w, measured.h);
    if (o_ == Objective::bestfitDist) return Score{static_cast<double>(a), static_cast<double>(b)};
    return static_cast<double>(a);
  }
  [[nodiscard]] std::size_t keys() const override { return o_ == Objective::bestfitDist ? 2 : 1; }

 private:
  Objective o_;
};

class WeightedSum final : public ObjectiveFunction {
 public:
  explicit WeightedSum(std::vector<std::pair<double, ObjectivePtr>> terms) : terms_(std::move(terms)) {}
  [[nodiscard]] Score score(const PlacementCandidate& c) const override {
    double sum = 0;
    for (const auto& [w, t] : terms_) sum += w * t->score(c).keys[0];
    return sum;
  }

 private:
  std::vector<std::pair<double, ObjectivePtr>> terms_;
};

class Lexicographic final : public ObjectiveFunction {
 public:
  explicit Lexicographic(std::vector<ObjectivePtr> parts) : parts_(std::move(parts)) {
    for (const auto& p : parts_) keys_ += p->keys();
  }
  [[nodiscard]] Score score(const PlacementCandidate& c) const override {
    Score out;
    out.size = 0;
    for (const auto& p : parts_) {
      const Score s = p->score(c);
      for (std::size_t k = 0; k < s.size; ++k) out.keys[out.size++] = s.keys[k];
    }
    return out;
  }
  [[nodiscard]] std::size_t keys() const override { return keys_; }

 private:
  std::vector<ObjectivePtr> parts_;
  std::size_t keys_ = 0;
};

}  // namespace

std::string describe(const PlacementCandidate& c) {
  const auto mm = [](const Rect& r) {
    return fmt::format("({}, {}, {} x {} mm)", to_mm(r.x), to_mm(r.y), to_mm(r.w), to_mm(r.h));
  };
  return fmt::format("the box {} in the region {}{}", mm(c.box), mm(c.region), c.rotated ? ", turned" : "");
}

ObjectivePtr make_objective(std::function<Score(const PlacementCandidate&)> score, std::size_t keys) {
  if (!score) throw std::invalid_argument("make_objective: no function");
  if (keys < 1 || keys > Score::kMaxKeys) throw std::invalid_argument(fmt::format("an objective returns 1 to {} numbers", Score::kMaxKeys));
  return std::make_shared<FunctionObjective>(std::move(score), keys);
}

ObjectivePtr builtin_objective(Objective objective) { return std::make_shared<BuiltinObjective>(objective); }

ObjectivePtr weighted_sum(std::vector<std::pair<double, ObjectivePtr>> terms) {
  if (terms.empty()) throw std::invalid_argument("weighted_sum: no terms");
  for (const auto& [w, t] : terms) {
    if (!std::isfinite(w)) throw std::invalid_argument("weighted_sum: a weight is not a finite number");
    if (!t || t->keys() != 1) throw std::invalid_argument("weighted_sum: every term must be an objective of one number");
  }
  return std::make_shared<WeightedSum>(std::move(terms));
}

ObjectivePtr lexicographic(std::vector<ObjectivePtr> parts) {
  std::size_t keys = 0;
  for (const auto& p : parts) {
    if (!p) throw std::invalid_argument("lexicographic: a part is null");
    keys += p->keys();
  }
  if (parts.empty() || keys > Score::kMaxKeys)
    throw std::invalid_argument(fmt::format("lexicographic: 1 to {} numbers in all, not {}", Score::kMaxKeys, keys));
  return std::make_shared<Lexicographic>(std::move(parts));
}

Score checked_score(const ObjectiveFunction& objective, const std::string& name, const PlacementCandidate& c) {
  const Score s = objective.score(c);
  if (s.size != objective.keys())
    throw std::invalid_argument(fmt::format("objective '{}' returned {} numbers for {}, it declares {}", name, s.size,
                                            describe(c), objective.keys()));
  for (std::size_t k = 0; k < s.size; ++k)
    if (!std::isfinite(s.keys[k]))
      throw std::invalid_argument(fmt::format("objective '{}' gave {} for {}: a score must be finite", name, s.keys[k], describe(c)));
  return s;
}

}  // namespace graspack::packing
