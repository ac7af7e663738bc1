// The robot's error levels, the tray loops' names, scripted faults and the
// margins derived from the errors.
#include "graspack/executor/tidy.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <charconv>
#include <opencv2/core.hpp>

namespace graspack::executor {

ExecutionErrors ExecutionErrors::level(const std::string& name) {
  if (name == "none") return {};
  if (name == "low") return {0.5, 0.5, 0.3, 0.5, 0.5};
  if (name == "medium") return {1.0, 1.0, 0.5, 1.0, 1.0};
  if (name == "high") return {3.0, 3.0, 1.5, 3.0, 3.0};
  throw std::invalid_argument(fmt::format("unknown error level '{}': expected none, low, medium or high", name));
}

std::string_view name(TrayLoop loop) {
  switch (loop) {
    case TrayLoop::open: return "open";
    case TrayLoop::observe: return "observe";
    case TrayLoop::correct: return "correct";
  }
  return "?";
}

TrayLoop tray_loop_named(const std::string& n) {
  for (const TrayLoop l : {TrayLoop::open, TrayLoop::observe, TrayLoop::correct})
    if (n == name(l)) return l;
  throw std::invalid_argument(fmt::format("unknown tray loop '{}': expected open, observe or correct", n));
}

std::string_view name(PickOrder order) { return order == PickOrder::paper ? "paper" : "best_place"; }

PickOrder pick_order_named(const std::string& n) {
  for (const PickOrder o : {PickOrder::paper, PickOrder::best_place})
    if (n == name(o)) return o;
  throw std::invalid_argument(fmt::format("unknown pick order '{}': expected paper or best_place", n));
}

Faults Faults::parse(const std::string& text) {
  Faults f;
  if (text == "none" || text.empty()) return f;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    const std::size_t colon = item.find(':');
    const std::string key = item.substr(0, colon);
    double* slot = key == "slip" ? &f.slip : key == "drop" ? &f.drop : key == "noise" ? &f.noise : nullptr;
    if (!slot || colon == std::string::npos)
      throw std::invalid_argument(fmt::format("faults '{}': expected slip:P, drop:P and noise:P, comma-separated", text));
    const std::string value = item.substr(colon + 1);
    double v = -1;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || ec != std::errc{} || end != value.data() + value.size() || !(v >= 0 && v <= 1))
      throw std::invalid_argument(fmt::format("faults '{}': {} must be a probability in [0, 1]", text, key));
    *slot = v;
    at = comma + 1;
  }
  return f;
}

double error_safety_mm(const ExecutionErrors& e, double k, double half_length_mm, double floor_mm) {
  constexpr double rad = CV_PI / 180;
  const double turn = std::sqrt(2 * std::pow(e.yaw_deg * rad, 2) + std::pow(e.slip_deg * rad, 2));
  const double sigma = std::sqrt(2 * e.position_mm * e.position_mm + e.slip_mm * e.slip_mm + std::pow(half_length_mm * turn, 2));
  return std::max(floor_mm, k * std::sqrt(2.0) * sigma);
}

double error_clearance_mm(const ExecutionErrors& e, double k, double jaw_length_mm, double floor_mm) {
  const double turn = jaw_length_mm / 2 * e.yaw_deg * CV_PI / 180;
  const double sigma = std::sqrt(e.position_mm * e.position_mm + std::pow(e.opening_mm / 2, 2) + turn * turn);
  return std::max(floor_mm, k * sigma);
}

std::string to_string(const StepOutcome& o) {
  struct Name {
    std::string operator()(NoPlace) const { return "no_place"; }
    std::string operator()(grasp::PlanStatus s) const { return "plan:" + std::string(grasp::name(s)); }
    std::string operator()(grasp::Outcome g) const { return std::string(grasp::name(g)); }
  };
  return std::visit(Name{}, o);
}

}  // namespace graspack::executor
