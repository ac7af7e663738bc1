// The one table of grasp planners: the built-ins below, then those
// registered at run time (register_planner). To add a built-in: write its file
// pair (a class derived from GraspPlanner), add a row here and its .cpp to
// src/CMakeLists.txt.
#include <fmt/format.h>

#include <cctype>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "graspack/grasp/antipodal_planner.hpp"
#include "graspack/grasp/box_planner.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/planner.hpp"
#include "graspack/grasp/target.hpp"

namespace graspack::grasp {
namespace {

struct Entry {
  PlannerInfo info;
  std::function<std::unique_ptr<GraspPlanner>()> make;
  std::string name, summary, version, origin;  // a registered entry's strings, which `info` views
};

std::deque<Entry> builtins() {
  std::deque<Entry> r;
  const auto add = [&](std::string_view name, std::string_view summary, std::function<std::unique_ptr<GraspPlanner>()> make) {
    r.push_back(Entry{{name, summary}, std::move(make), {}, {}, {}, {}});
  };
  add("hough", "paper: Hough-transform parallel edge pairs rated by jaw length, clearance and torque, Ceres-refined",
      [] { return std::unique_ptr<GraspPlanner>(std::make_unique<HoughPlanner>()); });
  add("hough_unrefined", "the paper's Hough planner without the Ceres refinement of the chosen pair", [] {
    PlannerParams p;
    p.refine = false;
    return std::unique_ptr<GraspPlanner>(std::make_unique<HoughPlanner>(p));
  });
  add("antipodal", "whole contour: outermost contacts in every jaw strip, friction cones, clearance, robustness to pose error",
      [] { return std::unique_ptr<GraspPlanner>(std::make_unique<AntipodalPlanner>()); });
  add("box", "baseline: across the modelled box's shorter side at its centre (the longer side if blocked)",
      [] { return std::unique_ptr<GraspPlanner>(std::make_unique<BoxPlanner>()); });
  return r;
}

// A deque: registering appends without moving the entries `info` views.
struct Registry {
  std::mutex mutex;
  std::deque<Entry> entries = builtins();
  std::size_t builtin_count = entries.size();
  std::vector<PlannerInfo> infos;
};
Registry& registry() {
  static Registry r;
  return r;
}

bool is_label(std::string_view s) {
  if (s.empty() || s.size() > 64) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

}  // namespace

const std::vector<PlannerInfo>& grasp_planners() {
  Registry& r = registry();
  if (r.infos.size() != r.entries.size()) {  // after a registration
    r.infos.clear();
    for (const Entry& e : r.entries) r.infos.push_back(e.info);
  }
  return r.infos;
}

std::vector<PlannerInfo> builtin_grasp_planners() {
  const auto& all = grasp_planners();
  return {all.begin(), all.begin() + static_cast<std::ptrdiff_t>(registry().builtin_count)};
}

std::string grasp_planner_names(std::string_view separator) {
  std::string out;
  for (const Entry& e : registry().entries) (out += out.empty() ? "" : std::string(separator)) += e.info.name;
  return out;
}

std::unique_ptr<GraspPlanner> make_grasp_planner(std::string_view name) {
  for (const Entry& e : registry().entries)
    if (e.info.name == name) return e.make();
  throw std::invalid_argument(fmt::format("unknown grasp planner '{}' (known: {})", name, grasp_planner_names()));
}

void register_planner(const std::string& name, std::function<std::unique_ptr<GraspPlanner>()> make, const std::string& summary,
                      const std::string& version, const std::string& origin) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (!is_label(name))
    throw std::invalid_argument(fmt::format("planner name '{}': letters, digits, '_', '-', '.' only (1-64)", name.substr(0, 64)));
  if (!make) throw std::invalid_argument(fmt::format("planner '{}': no factory", name));
  for (const Entry& e : r.entries)
    if (e.info.name == name)
      throw std::invalid_argument(fmt::format("grasp planner '{}' is already registered ({})", name,
                                              e.info.builtin ? "built in" : "by another plugin or program"));
  r.entries.push_back(Entry{{}, std::move(make), name, summary, version, origin});
  Entry& e = r.entries.back();
  e.info = PlannerInfo{e.name, e.summary, false, e.version, e.origin};
}

void set_planner_origin(const std::string& name, const std::string& origin) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  for (Entry& e : r.entries)
    if (e.info.name == name && !e.info.builtin) {
      e.origin = origin;
      e.info.origin = e.origin;
    }
}

std::optional<Target> choose_target(const std::vector<vision::ObjectModel>& models, const TargetRule& rule,
                                    const std::function<bool(std::size_t)>& accept) {
  for (std::size_t m = 0; m < models.size(); ++m) {
    if (rule.whole_outline_only && (models[m].occluded || models[m].touches_border)) continue;
    if (accept && !accept(m)) continue;
    return Target{m, obstacles_for(models, m)};
  }
  return std::nullopt;
}

Outlines obstacles_for(const std::vector<vision::ObjectModel>& models, std::size_t target, bool include_occluded) {
  Outlines out;
  for (std::size_t m = 0; m < models.size(); ++m)
    if (m != target && (include_occluded || !models[m].occluded)) out.push_back(models[m].contour);
  return out;
}

}  // namespace graspack::grasp
