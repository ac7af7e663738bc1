#include "graspack/experiment/listing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "graspack/experiment/definition.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/packing/algorithm.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
namespace {

std::string yes(bool b) { return b ? "yes" : "no"; }

Listing algorithms(bool objectives_only) {
  Listing l;
  l.header = objectives_only ? std::vector<std::string>{"name", "builtin", "version", "origin", "summary"}
                             : std::vector<std::string>{"name",        "family",     "builtin",  "split",   "free_regions",
                                                        "occupy",      "ties",       "policies", "version", "origin",
                                                        "summary"};
  for (const packing::Algorithm a : packing::all_algorithms()) {
    const auto& i = a.info();
    if (objectives_only && !packing::is_paper_objective(a)) continue;
    const std::string origin = i.builtin ? "built-in" : std::string(i.origin);
    if (objectives_only) {
      l.rows.push_back({std::string(i.name), yes(i.builtin), std::string(i.version), origin, std::string(i.summary)});
      continue;
    }
    l.rows.push_back({std::string(i.name), std::string(i.family), yes(i.builtin),
                      i.takes_split_rule ? "maximal|guillotine" : std::string(i.split_label), yes(i.keeps_free_regions),
                      yes(i.can_occupy), yes(i.breaks_ties), yes(i.takes_policies), std::string(i.version), origin,
                      std::string(i.summary)});
  }
  return l;
}

Listing planners() {
  Listing l;
  l.header = {"name", "builtin", "version", "origin", "summary"};
  for (const grasp::PlannerInfo& p : grasp::grasp_planners())
    l.rows.push_back({std::string(p.name), yes(p.builtin), std::string(p.version), p.builtin ? "built-in" : std::string(p.origin),
                      std::string(p.summary)});
  return l;
}

Listing kinds() {
  Listing l;
  l.header = {"name", "section", "keys", "summary"};
  for (const KindInfo& k : experiment_kind_infos())
    l.rows.push_back({std::string(k.name), fmt::format("[{}]", k.name), std::to_string(k.keys().size()), std::string(k.summary)});
  return l;
}

Listing keys() {
  Listing l;
  l.header = {"kind", "section", "key", "flag", "type", "unit", "default", "command_default", "doc"};
  const auto add = [&](std::string_view kind, const Key& k) {
    l.rows.push_back({std::string(kind), std::string(k.section), std::string(k.name), std::string(k.flag), std::string(name(k.type)),
                      std::string(k.unit), std::string(k.fallback), std::string(k.flag_fallback), std::string(k.doc)});
  };
  for (const Key& k : common_keys()) add("all", k);
  for (const KindInfo& kind : experiment_kind_infos())
    for (const Key& k : kind.keys())
      if (!k.section.empty() || k.name != "output" || !k.flag_fallback.empty()) add(kind.name, k);
  return l;
}

}  // namespace

Listing list_registered(const std::string& what) {
  if (what == "algorithms") return algorithms(false);
  if (what == "objectives") return algorithms(true);
  if (what == "planners") return planners();
  if (what == "kinds") return kinds();
  if (what == "keys") return keys();
  throw std::invalid_argument(fmt::format("unknown list '{}': expected algorithms, objectives, planners, kinds or keys", what));
}

std::string format_listing(const Listing& l, const std::string& format) {
  std::ostringstream out;
  if (format == "csv") {
    io::CsvWriter w(out, l.header);
    for (const auto& r : l.rows) w.row_cells(r);
  } else if (format == "json") {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& r : l.rows) {
      nlohmann::ordered_json o;
      for (std::size_t c = 0; c < l.header.size(); ++c) o[l.header[c]] = r[c];
      j.push_back(o);
    }
    out << j.dump(2) << "\n";
  } else if (format == "text") {
    std::vector<std::size_t> width(l.header.size());
    for (std::size_t c = 0; c < l.header.size(); ++c) {
      width[c] = l.header[c].size();
      for (const auto& r : l.rows) width[c] = std::max(width[c], r[c].size());
    }
    const auto line = [&](const std::vector<std::string>& cells) {
      std::string s;
      for (std::size_t c = 0; c < cells.size(); ++c)
        s += c + 1 == cells.size() ? cells[c] : fmt::format("{:<{}}  ", cells[c], width[c]);
      out << s << "\n";
    };
    line(l.header);
    for (const auto& r : l.rows) line(r);
  } else {
    throw std::invalid_argument(fmt::format("--format: '{}': expected text, csv or json", format));
  }
  return out.str();
}

}  // namespace graspack::experiment
