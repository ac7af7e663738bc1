#include "graspack/runner/cells.hpp"
#include "graspack/runner/schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "graspack/runner/metadata.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"

namespace graspack::runner {
namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  const auto num = [&](std::string_view v, int& out) {
    const auto r = std::from_chars(v.data(), v.data() + v.size(), out);
    return r.ec == std::errc() && r.ptr == v.data() + v.size() && !v.empty();
  };
  if (slash == std::string::npos || !num(std::string_view(text).substr(0, slash), s.k) ||
      !num(std::string_view(text).substr(slash + 1), s.n))
    throw std::invalid_argument(fmt::format("--shard '{}': expected K/N, e.g. 3/8", text));
  if (s.n < 1 || s.n > 100000) throw std::invalid_argument(fmt::format("--shard '{}': N must be in 1..100000", text));
  if (s.k < 1 || s.k > s.n)
    throw std::invalid_argument(fmt::format("--shard '{}': K counts from 1 to N (SLURM: #SBATCH --array=1-N)", text));
  return s;
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t total, Shard s) {
  const auto at = [&](int k) { return total * static_cast<std::size_t>(k) / static_cast<std::size_t>(s.n); };
  return {at(s.k - 1), at(s.k)};
}

namespace {
std::string stem_of(const std::string& path) {
  return path.size() > 4 && path.compare(path.size() - 4, 4, ".csv") == 0 ? path.substr(0, path.size() - 4) : path;
}
}  // namespace

std::string shard_path(const std::string& path, Shard s) {
  if (s.whole()) return path;
  return fmt::format("{}.part-{}-of-{}.csv", stem_of(path), s.k, s.n);
}

std::string role_path(const std::string& path, const std::string& role) { return stem_of(path) + "_" + role + ".csv"; }

std::string journal_path(const std::string& first_output) { return first_output + ".journal"; }

double read_number(std::string_view cell) {
  if (cell.empty()) return std::nan("");
  double v = 0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
    throw std::logic_error("schema: '" + std::string(cell) + "' is not a number");
  return v;
}

std::int64_t read_integer(std::string_view cell) {
  std::int64_t v = 0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
    throw std::logic_error("schema: '" + std::string(cell) + "' is not an integer");
  return v;
}

std::string failure_note(const CellRun& run, const std::string& out, bool& ok) {
  if (run.failed == 0) return "";
  ok = false;
  return fmt::format("{} cells failed (cell_status failed, error_message in {}); first: {}\n", run.failed, out,
                     run.first_error);
}

std::string failed_row(const std::string& header, std::vector<std::string> keys) {
  const std::size_t columns = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  keys.resize(std::max(columns, keys.size()));
  return io::csv_line(keys);
}

namespace {

// Paths in a sidecar are kept relative to it when beside it, so shards copied
// off cluster nodes into one folder still merge.
std::string sidecar_ref(const std::string& sidecar, const std::string& path) {
  const fs::path a = fs::path(sidecar).parent_path(), b = fs::path(path);
  if (b.parent_path() == a) return b.filename().string();
  return fs::absolute(b).string();
}
std::string resolve_ref(const std::string& sidecar, const std::string& ref) {
  const fs::path r(ref);
  return r.is_absolute() ? ref : (fs::path(sidecar).parent_path() / r).string();
}

// Each further output (a summary, a trace) gets a sidecar of its own that
// says what it is and which run's main output it belongs to.
std::vector<std::string> role_sidecars(const CellPlan& plan) {
  std::vector<std::string> out;
  for (std::size_t o = 1; o < plan.outputs.size(); ++o) out.push_back(sidecar_for(plan.outputs[o].path));
  return out;
}

void add_role_sidecars(io::OutputSet& files, const CellPlan& plan, const std::string& meta, const nlohmann::ordered_json& m) {
  const std::vector<std::string> paths = role_sidecars(plan);
  for (std::size_t o = 1; o < plan.outputs.size(); ++o) {
    if (paths[o - 1].empty()) continue;
    nlohmann::ordered_json r = m;
    r.erase("shard");
    r["role"] = plan.outputs[o].role;
    r["main_sidecar"] = sidecar_ref(paths[o - 1], meta);
    files.add(paths[o - 1], r.dump(2) + "\n");
  }
}

}  // namespace

namespace {

// Every output, its sidecars and the journal, refused before any work when
// they may not be written; returns the main sidecar's path.
std::string check_plan_outputs(const CellPlan& plan, const RunControl& control, const std::string& jpath) {
  if (plan.cells > kMaxCells)
    throw io::InputError(control.config, 0,
                         fmt::format("experiment {} has {} cells, more than the {} one run may hold; split it into "
                                     "several experiments",
                                     plan.experiment, plan.cells, kMaxCells));
  const std::string meta = sidecar_for(plan.outputs.front().path);
  if (meta.empty())
    throw io::InputError(plan.outputs.front().path, 0,
                         "an experiment writes files (its journal and sidecar sit beside them): give a file path");
  {
    std::vector<io::OutputSpec> specs;
    for (const auto& o : plan.outputs) specs.push_back({"output '" + o.role + "'", o.path});
    specs.push_back({"the sidecar", meta});
    const std::vector<std::string> sidecars = role_sidecars(plan);
    for (std::size_t o = 1; o < plan.outputs.size(); ++o)
      specs.push_back({"the sidecar of output '" + plan.outputs[o].role + "'", sidecars[o - 1]});
    specs.push_back({"the journal", jpath});
    // The journal may exist (resume); it only must not be one of the outputs.
    const bool journal_exists = fs::exists(jpath);
    if (journal_exists) specs.pop_back();
    io::check_outputs(specs, control.overwrite);
  }
  return meta;
}

using Done = std::vector<std::optional<io::CellLines>>;

// The journal: resumed (its cells into `done`) or started anew.
io::JournalWriter open_journal(const CellPlan& plan, const RunControl& control, const std::string& jpath, const std::string& identity,
                               CellRun& result, Done& done) {
  std::error_code ec;
  if (control.resume && fs::exists(jpath, ec)) {
    io::JournalContents j = io::read_journal(jpath, plan.outputs.size());
    if (j.identity != identity)
      throw io::InputError(jpath, 1,
                           "the journal belongs to another run (" + j.identity + ", this is " + identity +
                               "); delete it or pass --force without --resume");
    for (auto& [cell, lines] : j.cells) {
      if (cell < result.first || cell >= result.end) throw io::InputError(jpath, 0, "journal holds a cell outside the shard");
      done[cell - result.first] = std::move(lines);
      ++result.resumed;
    }
    std::cerr << fmt::format("{}: resuming from {}: {} of {} cells already done{}\n", plan.experiment, jpath,
                             result.resumed, done.size(), j.torn_tail ? " (dropped a torn record)" : "");
    return io::JournalWriter::resume(jpath, j.valid_bytes);
  }
  if (control.resume) std::cerr << fmt::format("{}: no journal {}: nothing to resume, running all cells\n", plan.experiment, jpath);
  if (!control.resume && fs::exists(jpath, ec) && control.overwrite == io::Overwrite::refuse)
    throw io::InputError(jpath, 0, "an interrupted run left this journal: pass --resume to continue it or --force to start over");
  return io::JournalWriter::create(jpath, identity);
}

// Runs the cells not done, in parallel, journalling each as it finishes.
void run_todo(const CellPlan& plan, const RunControl& control, CellRun& result, Done& done, io::JournalWriter& journal) {
  result.threads = control.jobs > 0 ? control.jobs : tbb::this_task_arena::max_concurrency();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < done.size(); ++i)
    if (!done[i]) todo.push_back(result.first + i);
  const auto status = [&](io::CellLines& lines, const std::string& error) {
    for (std::size_t o = 0; o < plan.outputs.size(); ++o)
      if (plan.outputs[o].per_cell)
        for (std::string& line : lines[o]) {
          line += error.empty() ? ",ok," : ",failed,";
          io::append_csv_field(line, error);
        }
  };
  tbb::task_arena arena(result.threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t t) {
      const std::size_t cell = todo[t];
      io::CellLines lines;
      std::string error;
      try {
        lines = plan.run(cell);
      } catch (const std::exception& e) {
        if (!plan.failed) throw;
        error = e.what();
        lines = plan.failed(cell);
      }
      if (lines.size() != plan.outputs.size()) throw std::logic_error("cell produced the wrong number of outputs");
      // One line per row (merge counts rows by lines): no line breaks in the message.
      error = error.substr(0, 1000);
      std::replace_if(error.begin(), error.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
      status(lines, error);
      journal.write(cell, lines);
      done[cell - result.first] = std::move(lines);
    });
  });
  result.ran = todo.size();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

}

// Failed cells, resumed ones included: their per-cell row ends in ",failed,<message>".
void count_failures(const CellPlan& plan, const Done& done, CellRun& result) {
  for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
    if (!plan.outputs[o].per_cell) continue;
    for (std::size_t i = 0; i < done.size(); ++i)
      for (const std::string& line : (*done[i])[o]) {
        if (line.ends_with(",ok,")) continue;
        const io::CsvTable row = io::CsvTable::parse(
            io::TextFile::from_string(plan.outputs[o].path, plan.outputs[o].header + ",cell_status,error_message\n" + line + "\n"), {});
        if (row.size() == 1 && row.text(0, "cell_status") == "failed") {
          if (result.failed++ == 0)
            result.first_error = fmt::format("cell {}: {}", result.first + i, row.text(0, "error_message"));
        }
      }
  }
}

// The outputs, their sidecars (with the shard's place) and the cells' files, all or none.
void write_outputs(const CellPlan& plan, const RunControl& control, const std::string& meta, const std::string& jpath,
                   const Done& done, const CellRun& result) {
  nlohmann::ordered_json m = nlohmann::ordered_json::parse(
      metadata_json(plan.experiment, control.config.empty() ? "command line" : control.config, result.threads,
                    result.seconds));
  nlohmann::ordered_json outs = nlohmann::ordered_json::array();
  for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
    std::size_t rows = 0;
    for (const auto& cell : done) rows += (*cell)[o].size();
    // merge checks each shard's row count against this, so a damaged part is refused
    outs.push_back({{"role", plan.outputs[o].role}, {"path", sidecar_ref(meta, plan.outputs[o].path)}, {"rows", rows}});
  }
  m["shard"] = {{"k", control.shard.k},          {"n", control.shard.n},   {"cells_total", plan.cells},
                {"first_cell", result.first},    {"end_cell", result.end}, {"identity", plan.identity},
                {"resumed_cells", result.resumed}, {"outputs", outs}};
  io::OutputSet files(control.overwrite);
  for (std::size_t o = 0; o < plan.outputs.size(); ++o) files.add(plan.outputs[o].path, result.csv[o]);
  files.add(meta, m.dump(2) + "\n");
  add_role_sidecars(files, plan, meta, m);
  files.take(*plan.files);
  try {
    files.commit();
  } catch (const io::InputError& e) {
    throw io::InputError(e.file(), e.line(),
                         fmt::format("{}; nothing was written, the finished cells stay in {}: run again with --resume",
                                     e.message(), jpath));
  }
}

}  // namespace

CellRun run_cells(const CellPlan& plan, const RunControl& control) {
  if (plan.outputs.empty()) throw std::logic_error("run_cells: no outputs");
  const std::string jpath = journal_path(plan.outputs.front().path);
  const std::string meta = check_plan_outputs(plan, control, jpath);
  const std::string identity = fmt::format("{} shard {}/{} cells {}", plan.identity, control.shard.k, control.shard.n, plan.cells);
  CellRun result;
  result.total = plan.cells;
  std::tie(result.first, result.end) = shard_range(plan.cells, control.shard);
  Done done(result.end - result.first);
  io::JournalWriter journal = open_journal(plan, control, jpath, identity, result, done);
  run_todo(plan, control, result, done, journal);
  count_failures(plan, done, result);
  // Outputs in cell order; all complete in memory before any is renamed into place.
  result.csv.assign(plan.outputs.size(), {});
  for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
    std::string& text = result.csv[o];
    text = plan.outputs[o].header + (plan.outputs[o].per_cell ? ",cell_status,error_message" : "") + "\n";
    for (const auto& cell : done)
      for (const std::string& line : (*cell)[o]) (text += line) += '\n';
  }
  write_outputs(plan, control, meta, jpath, done, result);
  journal.finish();
  return result;
}

namespace {

// One shard of a run, as its sidecar describes it.
struct Part {
  std::string file, meta;
  int k = 0, n = 0;
  std::size_t first = 0, end = 0, total = 0;
  std::string identity;
  std::vector<std::string> roles;  // the outputs' roles, in order
  std::vector<std::string> paths;  // per output role
  std::vector<std::size_t> rows;   // per output role, as the shard wrote them
  nlohmann::ordered_json json;
};

// The shard `f` through its sidecar: its place, its outputs and their rows.
Part read_part(const std::string& f) {
  Part p;
  p.file = f;
  p.meta = metadata_path(f);
  const std::string text = io::TextFile::read(p.meta, std::size_t{1} << 20).text();
  try {
    p.json = nlohmann::ordered_json::parse(text);
    const auto& s = p.json.at("shard");
    // Counts as written by a shard: a negative or wrapped one is this sidecar's damage.
    const auto count = [&](const nlohmann::ordered_json& v, const char* key, std::size_t hi) {
      if (!v.is_number_integer() || v.get<long long>() < 0 || static_cast<std::size_t>(v.get<long long>()) > hi)
        throw io::InputError(p.meta, 0, fmt::format("shard.{}: expected an integer in 0..{}, got {}", key, hi, v.dump()));
      return static_cast<std::size_t>(v.get<long long>());
    };
    p.n = static_cast<int>(count(s.at("n"), "n", 100000));
    p.k = static_cast<int>(count(s.at("k"), "k", static_cast<std::size_t>(p.n)));
    if (p.n < 1 || p.k < 1) throw io::InputError(p.meta, 0, "shard.k and shard.n count from 1");
    p.total = count(s.at("cells_total"), "cells_total", kMaxCells);
    p.first = count(s.at("first_cell"), "first_cell", p.total);
    p.end = count(s.at("end_cell"), "end_cell", p.total);
    if (p.first > p.end) throw io::InputError(p.meta, 0, "shard.first_cell is after shard.end_cell");
    p.identity = s.at("identity").get<std::string>();
    for (const auto& o : s.at("outputs")) {
      p.roles.push_back(o.at("role").get<std::string>());
      p.paths.push_back(resolve_ref(p.meta, o.at("path").get<std::string>()));
      p.rows.push_back(count(o.at("rows"), "outputs.rows", std::size_t{1} << 40));
    }
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(p.meta, 0, std::string("not a shard's metadata sidecar: ") + e.what());
  }
  if (fs::path(p.paths.front()).lexically_normal() != fs::path(f).lexically_normal() &&
      fs::path(p.paths.front()).filename() != fs::path(f).filename())
    throw io::InputError(p.meta, 0, "describes " + p.paths.front() + ", not " + f);
  p.paths.front() = f;
  return p;
}

// The parts, sorted, are the shards 1..n of one run, tiling its cells.
void check_tiling(std::vector<Part>& parts, int n, std::size_t total) {
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.k < b.k; });
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0 && parts[i].k == parts[i - 1].k)
      throw io::InputError(parts[i].file, 0, fmt::format("shard {}/{} given twice (also {})", parts[i].k, n, parts[i - 1].file));
  }
  if (static_cast<int>(parts.size()) != n) {
    std::vector<int> missing;
    std::size_t j = 0;
    for (int k = 1; k <= n; ++k) {
      if (j < parts.size() && parts[j].k == k) ++j;
      else missing.push_back(k);
    }
    throw io::InputError(parts.front().file, 0, fmt::format("shards {} of {} are missing", fmt::join(missing, ","), n));
  }
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].first != (i ? parts[i - 1].end : 0) || (i + 1 == parts.size() && parts[i].end != total))
      throw io::InputError(parts[i].meta, 0, "shard cell ranges do not tile the experiment");
}


// One role's CSV: every shard's rows after one header, each shard's row count checked.
std::string merge_role(const std::vector<Part>& parts, std::size_t r) {
  std::string merged, header;
  for (const Part& p : parts) {
    const std::string& path = p.paths[r];
    const io::TextFile t = io::TextFile::read(path);
    const std::string& text = t.text();
    const auto nl = text.find('\n');
    if (nl == std::string::npos) throw io::InputError(path, 1, "no CSV header line");
    const std::string h = text.substr(0, nl);
    if (header.empty()) {
      header = h;
      merged = h + "\n";
    } else if (h != header) {
      throw io::InputError(path, 1, "header differs from " + parts.front().paths[r]);
    }
    std::size_t lines = 0;
    for (std::size_t i = nl + 1; i < text.size(); ++i) lines += text[i] == '\n';
    if (!text.empty() && text.back() != '\n') ++lines;
    if (lines != p.rows[r])
      throw io::InputError(path, 0,
                           fmt::format("has {} rows but its sidecar {} records {}: the shard is damaged or was "
                                       "edited; run it again",
                                       lines, p.meta, p.rows[r]));
    merged.append(text, nl + 1, std::string::npos);
    if (!merged.empty() && merged.back() != '\n') merged += '\n';
  }
  return merged;
}

// The merged files may be written, and none of them is a shard being merged.
void check_merged_outputs(const std::vector<Part>& parts, const std::vector<std::string>& roles, const std::vector<std::string>& targets,
                          io::Overwrite overwrite) {
  std::vector<io::OutputSpec> specs = {{"--out", targets.front()}};
  for (std::size_t r = 1; r < targets.size(); ++r) specs.push_back({"merged " + roles[r], targets[r]});
  specs.push_back({"the merged sidecar", metadata_path(targets.front())});
  for (std::size_t r = 1; r < targets.size(); ++r) specs.push_back({"the sidecar of merged " + roles[r], metadata_path(targets[r])});
  io::check_outputs(specs, overwrite);
  for (const auto& s : specs)
    for (const Part& p : parts) {
      std::error_code ec;
      if (fs::equivalent(s.path, p.file, ec))
        throw io::InputError(s.path, 0, fmt::format("{} is the shard {}/{} being merged", s.flag, p.k, p.n));
    }
}

}  // namespace

void merge_shards(const std::vector<std::string>& files, const std::string& out, io::Overwrite overwrite) {
  if (files.empty()) throw std::invalid_argument("merge: give the shard CSVs");
  std::vector<Part> parts;
  for (const std::string& f : files) {
    Part p = read_part(f);
    if (!parts.empty() && (p.n != parts.front().n || p.total != parts.front().total || p.identity != parts.front().identity ||
                           p.roles != parts.front().roles))
      throw io::InputError(p.meta, 0,
                           fmt::format("shard of another run (experiment {}, {} shards) than {} ({} shards)", p.identity, p.n,
                                       parts.front().meta, parts.front().n));
    parts.push_back(std::move(p));
  }
  const std::vector<std::string> roles = parts.front().roles;
  check_tiling(parts, parts.front().n, parts.front().total);
  std::vector<std::string> targets = {out};
  for (std::size_t r = 1; r < roles.size(); ++r) targets.push_back(role_path(out, roles[r]));
  check_merged_outputs(parts, roles, targets, overwrite);
  io::OutputSet outs(overwrite);
  double wall = 0;
  for (std::size_t r = 0; r < roles.size(); ++r) outs.add(targets[r], merge_role(parts, r));
  nlohmann::ordered_json m = parts.front().json;
  m.erase("shard");
  nlohmann::ordered_json from = nlohmann::ordered_json::array();
  for (const Part& p : parts) {
    wall += p.json.value("wall_seconds", 0.0);
    from.push_back(p.file);
  }
  m["wall_seconds"] = wall;
  m["merged_from"] = from;
  outs.add(metadata_path(out), m.dump(2) + "\n");
  for (std::size_t r = 1; r < roles.size(); ++r) {
    nlohmann::ordered_json mr = m;
    mr["role"] = roles[r];
    mr["main_sidecar"] = sidecar_ref(metadata_path(targets[r]), metadata_path(out));
    outs.add(metadata_path(targets[r]), mr.dump(2) + "\n");
  }
  outs.commit();
}

}  // namespace graspack::runner
