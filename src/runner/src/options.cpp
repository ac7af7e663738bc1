#include "graspack/runner/options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <charconv>
#include <set>
#include <stdexcept>
#include <string_view>

#include "graspack/instances/br_generator.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/units.hpp"

namespace graspack::runner {
namespace {
int to_int(std::string_view s, const std::string& whole) {
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size())
    throw std::invalid_argument(fmt::format("bad range list '{}': '{}' is not an integer", whole, s));
  return v;
}
}  // namespace

std::vector<int> parse_ranges(const std::string& text, int lo, int hi, const std::string& what) {
  return naming(what, [&] { return parse_ranges(text, lo, hi); });
}

std::vector<int> parse_ranges(const std::string& text, int lo, int hi) {
  std::set<int> out;
  std::string_view rest(text);
  if (rest.empty()) throw std::invalid_argument("empty range list");
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view part = rest.substr(0, comma);
    const auto dash = part.find('-');
    const int a = to_int(part.substr(0, dash), text);
    const int b = dash == std::string_view::npos ? a : to_int(part.substr(dash + 1), text);
    if (a > b) throw std::invalid_argument(fmt::format("bad range '{}' in '{}': start after end", part, text));
    if (a < lo || b > hi)
      throw std::invalid_argument(fmt::format("range '{}' in '{}' is outside {}..{}", part, text, lo, hi));
    for (int v = a; v <= b; ++v) out.insert(v);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return {out.begin(), out.end()};
}

namespace {
std::vector<std::string> split_list(const std::string& text, char sep = ',') {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
}  // namespace

std::vector<std::string> parse_name_list(const std::string& text) {
  std::vector<std::string> out;
  for (std::string& name : split_list(text))
    if (!name.empty()) out.push_back(std::move(name));
  return out;
}

std::vector<int> parse_classes(const std::string& text, const std::string& what) {
  return naming(what, [&] { return parse_classes(text); });
}

std::vector<int> parse_classes(const std::string& text) {
  std::vector<int> out;
  for (const std::string& part : split_list(text)) {
    const auto dash = part.find('-');
    const int a = instances::BrClass::parse(part.substr(0, dash));
    const int b = dash == std::string::npos ? a : instances::BrClass::parse(part.substr(dash + 1));
    if (a > b) throw std::invalid_argument(fmt::format("class range '{}' runs backwards", part));
    for (int c = a; c <= b; ++c)
      if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

std::vector<instances::ItemStream> br_streams(const std::vector<int>& classes, const std::vector<int>& problems,
                                              instances::StreamOrder order, std::uint64_t seed) {
  std::vector<instances::ItemStream> out;
  for (int c : classes)
    for (int p : problems)
      out.push_back(instances::make_stream(instances::generate_br_problem(c, p), instances::BrClass::name(c), order, seed));
  return out;
}

void check_gripper(const packing::Gripper& g, const std::string& prefix) {
  const auto need = [&](bool ok, const char* field, double v, const char* range) {
    if (!ok) throw std::invalid_argument(fmt::format("{}{}: {} is outside {}", prefix, field, v, range));
  };
  need(std::isfinite(g.jaw_length_mm) && g.jaw_length_mm > 0 && g.jaw_length_mm <= 1000, "jaw-length-mm", g.jaw_length_mm, "(0, 1000]");
  need(std::isfinite(g.jaw_thickness_mm) && g.jaw_thickness_mm > 0 && g.jaw_thickness_mm <= 1000, "jaw-mm", g.jaw_thickness_mm, "(0, 1000]");
  need(std::isfinite(g.jaw_clearance_mm) && g.jaw_clearance_mm >= 0 && g.jaw_clearance_mm <= 1000, "clearance-mm", g.jaw_clearance_mm, "[0, 1000]");
  need(std::isfinite(g.max_opening_mm) && g.max_opening_mm > 0 && g.max_opening_mm <= 10000, "max-opening-mm", g.max_opening_mm, "(0, 10000]");
  need(std::isfinite(g.friction) && g.friction >= 0 && g.friction <= 2, "friction", g.friction, "[0, 2]");
}

std::string gripper_key(const packing::Gripper& g) {
  return fmt::format("{}/{}/{}/{}/{}", g.jaw_length_mm, g.jaw_thickness_mm, g.jaw_clearance_mm, g.max_opening_mm, g.friction);
}

std::pair<std::int64_t, std::int64_t> parse_tray(const std::string& text, const std::string& what) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 == text.size())
    throw std::invalid_argument(fmt::format("{} '{}': expected LxW in mm, e.g. 587x233", what, text));
  constexpr std::int64_t kMaxUm = std::int64_t{1'000'000} * 1000;
  const auto side = [&](std::string_view part, const char* name) {
    try {
      return io::parse_mm_to_um(part, 1, kMaxUm, "", 0, name);
    } catch (const io::InputError& e) {
      throw std::invalid_argument(fmt::format("{} '{}': {}", what, text, e.message()));
    }
  };
  return {side(std::string_view(text).substr(0, x), "length"), side(std::string_view(text).substr(x + 1), "width")};
}

std::vector<packing::Algorithm> parse_algorithms(const std::string& text) {
  std::vector<packing::Algorithm> out;
  auto add = [&](packing::Algorithm a) {
    if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
  };
  for (const std::string& name : split_list(text)) {
    if (name == "all" || name == "paper" || name == "baselines") {
      // all: every registered algorithm; paper and baselines: graspack's own.
      for (auto a : packing::all_algorithms())
        if (name == "all" || (a.info().builtin && (name == "paper") == packing::is_paper_objective(a))) add(a);
    } else if (auto a = packing::parse_algorithm(name)) {
      add(*a);
    } else {
      throw std::invalid_argument(fmt::format("unknown algorithm '{}' (see --help)", name));
    }
  }
  return out;
}

std::vector<packing::SplitRule> parse_splits(const std::string& text) {
  std::vector<packing::SplitRule> out;
  for (const std::string& name : split_list(text)) {
    const auto s = packing::parse_split(name);
    if (!s) throw std::invalid_argument(fmt::format("unknown split rule '{}': expected maximal or guillotine", name));
    if (std::find(out.begin(), out.end(), *s) == out.end()) out.push_back(*s);
  }
  return out;
}

packing::Margins parse_margin_values(double jaw, double clearance, double safety) {
  for (double v : {jaw, clearance, safety})
    if (!std::isfinite(v) || v < 0 || v > 1000)
      throw std::invalid_argument(fmt::format("margin {} mm is not a number in 0..1000", v));
  return {jaw, clearance, safety};
}

std::vector<packing::MarginPolicy> parse_policies(const std::string& text) {
  std::vector<packing::MarginPolicy> out;
  for (const std::string& name : split_list(text)) {
    const auto p = packing::parse_policy(name);
    if (!p) throw std::invalid_argument(fmt::format("unknown margin policy '{}': expected {}", name, packing::policy_names()));
    if (std::find(out.begin(), out.end(), *p) == out.end()) out.push_back(*p);
  }
  if (out.empty()) throw std::invalid_argument("no margin policy given");
  return out;
}

std::vector<bool> parse_jaw_axes(const std::string& text) {
  std::vector<bool> out;
  for (const std::string& name : split_list(text)) {
    if (name != "fixed" && name != "free")
      throw std::invalid_argument(fmt::format("unknown jaw-axis rule '{}': expected fixed or free", name));
    if (std::find(out.begin(), out.end(), name == "free") == out.end()) out.push_back(name == "free");
  }
  if (out.empty()) throw std::invalid_argument("no jaw-axis rule given");
  return out;
}

std::vector<packing::Margins> parse_margins(const std::string& text) {
  std::vector<packing::Margins> out;
  for (const std::string& item : split_list(text)) {
    packing::Margins m;
    if (item == "none") {
      m = packing::Margins::none();
    } else if (item == "gripper") {
      m = packing::Margins::of(packing::Gripper{});
    } else {
      const auto parts = split_list(item, '/');
      if (parts.size() != 3)
        throw std::invalid_argument(fmt::format("margin setting '{}': expected none, gripper or JAW/CLEARANCE/SAFETY", item));
      double v[3];
      for (int i = 0; i < 3; ++i) {
        std::size_t used = 0;
        try {
          v[i] = std::stod(parts[static_cast<std::size_t>(i)], &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != parts[static_cast<std::size_t>(i)].size())
          throw std::invalid_argument(fmt::format("margin setting '{}': '{}' is not a number", item, parts[static_cast<std::size_t>(i)]));
      }
      m = parse_margin_values(v[0], v[1], v[2]);
    }
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

std::vector<double> parse_number_list(const std::string& s, double lo, double hi, const char* flag) {
  std::vector<double> out;
  for (const std::string& part : split_list(s)) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(v) || v < lo || v > hi)
      throw std::invalid_argument(fmt::format("{}: '{}' is not a number in {}..{}", flag, part, lo, hi));
    out.push_back(v);
  }
  return out;
}

}  // namespace graspack::runner
