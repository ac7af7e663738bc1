// The pack kind's CSV: its columns (one schema writes and reads them).
#include "graspack/runner/options.hpp"
#include "graspack/instances/br_generator.hpp"
#include "sweep_reader.hpp"
#include "graspack/experiment/pack_sweep.hpp"
#include "graspack/analysis/compare.hpp"
#include "graspack/core/prng.hpp"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>

#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/units.hpp"
#include "graspack/packing/layout_io.hpp"
#include "graspack/validation/packing_adapter.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner

namespace {
template <typename T>
std::string opt(const std::optional<T>& v) {
  return v ? fmt::format("{}", *v) : std::string();
}
template <typename T>
std::optional<T> read_opt(std::string_view v) {
  if (v.empty()) return std::nullopt;
  if constexpr (std::is_floating_point_v<T>) return read_number(v);
  else return static_cast<T>(read_integer(v));
}
}  // namespace

Schema<PackRow> pack_schema(bool validate, bool bounds, bool lookahead) {
  using C = io::CsvWriter;
  using R = PackRow;
  std::vector<Column<R>> cols = {
      {"class", [](const R& r) { return r.label; }, [](R& r, std::string_view v) { r.label = v; }},
      {"problem", [](const R& r) { return C::cell(r.problem); },
       [](R& r, std::string_view v) { r.problem = static_cast<int>(read_integer(v)); }},
      {"stream_seed", [](const R& r) { return C::cell(r.stream_seed); },
       [](R& r, std::string_view v) { r.stream_seed = static_cast<std::uint64_t>(read_integer(v)); }},
      {"algorithm", [](const R& r) { return r.algorithm; }, [](R& r, std::string_view v) { r.algorithm = v; }},
      {"split", [](const R& r) { return r.split; }, [](R& r, std::string_view v) { r.split = v; }},
      {"jaw_mm", [](const R& r) { return C::cell(r.margins.jaw_mm); },
       [](R& r, std::string_view v) { r.margins.jaw_mm = read_number(v); }},
      {"clearance_mm", [](const R& r) { return C::cell(r.margins.clearance_mm); },
       [](R& r, std::string_view v) { r.margins.clearance_mm = read_number(v); }},
      {"safety_mm", [](const R& r) { return C::cell(r.margins.safety_mm); },
       [](R& r, std::string_view v) { r.margins.safety_mm = read_number(v); }},
      {"policy", [](const R& r) { return std::string(packing::name(r.margins.policy)); },
       [](R& r, std::string_view v) {
         const auto p = packing::parse_policy(v);
         if (!p) throw std::invalid_argument(fmt::format("unknown margin policy '{}'", v));
         r.margins.policy = *p;
       }},
      {"free_jaw_axis", [](const R& r) { return C::cell(int{r.margins.free_jaw_axis}); },
       [](R& r, std::string_view v) { r.margins.free_jaw_axis = read_integer(v) == 1; }},
      {"tie_seed", [](const R& r) { return opt(r.tie_seed); },
       [](R& r, std::string_view v) { r.tie_seed = read_opt<std::uint64_t>(v); }},
  };
  if (lookahead) {
    cols.push_back({"lookahead", [](const R& r) { return opt(r.lookahead); },
                    [](R& r, std::string_view v) { r.lookahead = read_opt<std::size_t>(v); }});
    cols.push_back({"lookahead_rule", [](const R& r) { return r.lookahead_rule; },
                    [](R& r, std::string_view v) { r.lookahead_rule = v; }});
  }
  std::vector<Column<R>> measured = {
      {"items", [](const R& r) { return C::cell(r.items); },
       [](R& r, std::string_view v) { r.items = static_cast<std::size_t>(read_integer(v)); }},
      {"placed", [](const R& r) { return opt(r.placed); }, [](R& r, std::string_view v) { r.placed = read_opt<std::size_t>(v); }},
      {"rejected", [](const R& r) { return opt(r.rejected); }},
      {"density", [](const R& r) { return C::cell(r.density); }, [](R& r, std::string_view v) { r.density = read_number(v); }},
      {"enlarged_density", [](const R& r) { return opt(r.enlarged_density); }},
      {"free_regions_max", [](const R& r) { return opt(r.free_regions_max); }},
      {"plan_us_mean", [](const R& r) { return opt(r.plan_us_mean); },
       [](R& r, std::string_view v) { r.plan_us_mean = read_opt<double>(v); }},
      {"plan_us_max", [](const R& r) { return opt(r.plan_us_max); },
       [](R& r, std::string_view v) { r.plan_us_max = read_opt<double>(v); }},
  };
  cols.insert(cols.end(), measured.begin(), measured.end());
  if (bounds) {
    cols.push_back({"bound_lp", [](const R& r) { return opt(r.bound_lp); },
                    [](R& r, std::string_view v) { r.bound_lp = read_opt<double>(v); }});
    cols.push_back({"bound_status", [](const R& r) { return r.bound_status; },
                    [](R& r, std::string_view v) { r.bound_status = v; }});
    cols.push_back({"bound_nodes", [](const R& r) { return opt(r.bound_nodes); },
                    [](R& r, std::string_view v) { r.bound_nodes = read_opt<std::int64_t>(v); }});
  }
  if (validate) {
    cols.push_back({"valid", [](const R& r) { return r.valid ? C::cell(*r.valid) : std::string(); },
                    [](R& r, std::string_view v) {
                      if (!v.empty()) r.valid = v == "1";
                    }});
    cols.push_back({"exact_density", [](const R& r) { return r.exact_density; },
                    [](R& r, std::string_view v) { r.exact_density = v; }});
    cols.push_back({"violations", [](const R& r) { return r.valid ? C::cell(r.violations) : std::string(); },
                    [](R& r, std::string_view v) {
                      if (!v.empty()) r.violations = static_cast<std::size_t>(read_integer(v));
                    }});
  }
  return Schema<PackRow>(std::move(cols));
}

std::vector<PackRow> read_pack_rows(const std::string& csv_text, const std::string& what) {
  const std::string header = csv_text.substr(0, csv_text.find('\n'));
  const bool validated = ("," + header + ",").find(",valid,") != std::string::npos;
  const bool bounds = ("," + header + ",").find(",bound_status,") != std::string::npos;
  const bool lookahead = ("," + header + ",").find(",lookahead,") != std::string::npos;
  return pack_schema(validated, bounds, lookahead).read(csv_text, what);
}

Schema<PackRow> pack_schema(const PackSweep& sweep) {
  return pack_schema(sweep.validate, sweep.knapsack_bound, sweep.lookahead_columns());
}

std::string pack_csv_header(const PackSweep& sweep, const std::string& experiment) {
  return pack_schema(sweep).header(experiment);
}

std::string pack_csv(const PackSweep& sweep, const std::vector<PackRow>& rows, const std::string& experiment) {
  const Schema<PackRow> schema = pack_schema(sweep);
  std::string out = schema.header(experiment) + "\n";
  for (const PackRow& r : rows) (out += schema.line(r, experiment)) += '\n';
  return out;
}

}  // namespace graspack::experiment
