// The one table of grasp planners. To add one: write its file pair (a class
// derived from GraspPlanner), add a row here and its .cpp to
// src/CMakeLists.txt.
#include <fmt/format.h>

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
  std::unique_ptr<GraspPlanner> (*make)();
};

const Entry kRegistry[] = {
    {{"hough", "paper: Hough-transform parallel edge pairs rated by jaw length, clearance and torque, Ceres-refined"},
     [] { return std::unique_ptr<GraspPlanner>(std::make_unique<HoughPlanner>()); }},
    {{"hough_unrefined", "the paper's Hough planner without the Ceres refinement of the chosen pair"},
     [] {
       PlannerParams p;
       p.refine = false;
       return std::unique_ptr<GraspPlanner>(std::make_unique<HoughPlanner>(p));
     }},
    {{"antipodal", "whole contour: outermost contacts in every jaw strip, friction cones, clearance, robustness to pose error"},
     [] { return std::unique_ptr<GraspPlanner>(std::make_unique<AntipodalPlanner>()); }},
    {{"box", "baseline: across the modelled box's shorter side at its centre (the longer side if blocked)"},
     [] { return std::unique_ptr<GraspPlanner>(std::make_unique<BoxPlanner>()); }},
};

}  // namespace

const std::vector<PlannerInfo>& grasp_planners() {
  static const std::vector<PlannerInfo> all = [] {
    std::vector<PlannerInfo> v;
    for (const Entry& e : kRegistry) v.push_back(e.info);
    return v;
  }();
  return all;
}

std::string grasp_planner_names(std::string_view separator) {
  std::string out;
  for (const Entry& e : kRegistry) (out += out.empty() ? "" : std::string(separator)) += e.info.name;
  return out;
}

std::unique_ptr<GraspPlanner> make_grasp_planner(std::string_view name) {
  for (const Entry& e : kRegistry)
    if (e.info.name == name) return e.make();
  throw std::invalid_argument(fmt::format("unknown grasp planner '{}' (known: {})", name, grasp_planner_names()));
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
