#include "graspack/instances/thpack.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"

namespace graspack::instances {
namespace {

using io::InputError;
using io::Line;

class Reader {
 public:
  explicit Reader(const io::TextFile& f) : f_(f), lines_(f.lines()) {}

  std::vector<Problem> read() {
    const Line& head = take("the number of problems P");
    expect_fields(head, 1, "the number of problems P");
    const auto count = static_cast<int>(integer(head, 0, 1, Limits::kMaxProblems, "number of problems P"));
    std::vector<Problem> problems;
    problems.reserve(static_cast<std::size_t>(count));
    std::map<int, long> line_of;  // problem number -> its header line
    for (int k = 1; k <= count; ++k) {
      const long line = next_ < lines_.size() ? lines_[next_].number : f_.end_line();
      problems.push_back(problem(k, count));
      const auto [it, fresh] = line_of.emplace(problems.back().number(), line);
      if (!fresh)
        throw InputError(f_.name(), line, fmt::format("problem number {} again (first on line {}); each problem needs its own",
                                                      it->first, it->second));
    }
    if (next_ < lines_.size())
      throw InputError(f_.name(), lines_[next_].number,
                       fmt::format("unexpected data after the last of the P = {} problems", count));
    return problems;
  }

 private:
  Problem problem(int k, int count) {
    const std::string ctx = fmt::format("problem {} of {}", k, count);
    const Line& h = take(fmt::format("'p seed' of {}", ctx));
    expect_fields(h, 2, fmt::format("'p seed' of {}", ctx));
    ProblemBuilder b;
    const auto number = static_cast<int>(integer(h, 0, 1, Limits::kMaxProblems, "problem number p"));
    b.number(number).seed(integer(h, 1, 0, std::int64_t{1} << 40, "seed"));
    const Line& c = take(fmt::format("the container 'L W H' of {}", ctx));
    expect_fields(c, 3, "the container 'L W H'");
    b.container(dim(c, 0, "container length"), dim(c, 1, "container width"), dim(c, 2, "container height"));
    const Line& nl = take(fmt::format("the number of box types n of {}", ctx));
    expect_fields(nl, 1, "the number of box types n");
    const auto n = static_cast<int>(integer(nl, 0, 1, Limits::kMaxBoxTypes, "number of box types n"));
    std::int64_t total = 0;
    for (int i = 1; i <= n; ++i) {
      const std::string what = fmt::format("box type {} of {} (problem {} declares n = {})", i, n, number, n);
      const Line& l = take(what);
      if (l.fields.size() != 8) {
        throw InputError(f_.name(), l.number,
                         fmt::format("expected {} as 8 fields 'i len f wid f hgt f count', got {} field{}{}", what,
                                     l.fields.size(), l.fields.size() == 1 ? "" : "s",
                                     l.fields.size() < 4 ? " (fewer box type lines than n?)" : ""));
      }
      const auto id = integer(l, 0, 1, Limits::kMaxBoxTypes, "box type index i");
      if (id != i)
        throw InputError(f_.name(), l.number, fmt::format("box type index is {}, expected {}", id, i));
      const std::array<int, 3> dims = {dim(l, 1, "box length"), dim(l, 3, "box width"), dim(l, 5, "box height")};
      const std::array<bool, 3> vertical = {flag(l, 2, "length"), flag(l, 4, "width"), flag(l, 6, "height")};
      const auto cnt = static_cast<int>(integer(l, 7, 1, Limits::kMaxItems, "box count"));
      total += cnt;
      if (total > Limits::kMaxItems)
        throw InputError(f_.name(), l.number,
                         fmt::format("problem {} has more than {} boxes in all", number, Limits::kMaxItems));
      b.add_box_type(dims, vertical, cnt);
      if (std::string why = check_box_type(BoxType{i, dims, vertical, cnt}); !why.empty())
        throw InputError(f_.name(), l.number, why);
    }
    try {
      return b.build();
    } catch (const std::invalid_argument& e) {
      throw InputError(f_.name(), h.number, e.what());
    }
  }

  const Line& take(const std::string& what) {
    if (next_ >= lines_.size())
      throw InputError(f_.name(), f_.end_line(), fmt::format("unexpected end of file: expected {}", what));
    return lines_[next_++];
  }
  void expect_fields(const Line& l, std::size_t n, const std::string& what) const {
    if (l.fields.size() != n)
      throw InputError(f_.name(), l.number,
                       fmt::format("expected {} ({} field{}), got {} field{}", what, n, n == 1 ? "" : "s",
                                   l.fields.size(), l.fields.size() == 1 ? "" : "s"));
  }
  std::int64_t integer(const Line& l, std::size_t i, std::int64_t lo, std::int64_t hi, std::string_view what) const {
    return io::parse_int(l.fields[i], lo, hi, f_.name(), l.number, what);
  }
  int dim(const Line& l, std::size_t i, std::string_view what) const {
    return static_cast<int>(integer(l, i, 1, Limits::kMaxDimension, what));
  }
  bool flag(const Line& l, std::size_t i, std::string_view side) const {
    const std::string_view f = l.fields[i];
    if (f != "0" && f != "1")
      throw InputError(f_.name(), l.number,
                       fmt::format("vertical-orientation flag after the {} must be 0 or 1, got '{}'", side, f));
    return f == "1";
  }

  const io::TextFile& f_;
  const std::vector<Line>& lines_;
  std::size_t next_ = 0;
};

}  // namespace

std::vector<Problem> read_thpack(const io::TextFile& file) { return Reader(file).read(); }

std::vector<Problem> read_thpack_file(const std::string& path) { return read_thpack(io::TextFile::read(path)); }

void write_thpack(std::ostream& out, const std::vector<Problem>& problems) {
  std::string s = fmt::format(" {}\n", problems.size());
  for (const Problem& p : problems) {
    const auto& c = p.container();
    fmt::format_to(std::back_inserter(s), " {} {}\n {} {} {}\n {}\n", p.number(), p.seed(), c[0], c[1], c[2],
                   p.types().size());
    for (const BoxType& t : p.types())
      fmt::format_to(std::back_inserter(s), " {} {} {} {} {} {} {} {}\n", t.id, t.dims[0], int{t.may_be_vertical[0]},
                     t.dims[1], int{t.may_be_vertical[1]}, t.dims[2], int{t.may_be_vertical[2]}, t.count);
  }
  out << s;
}

std::vector<Problem> read_thpack_problems(const std::string& path, const std::vector<int>& wanted) {
  const std::vector<Problem> all = read_thpack_file(path);
  std::vector<Problem> out;
  for (int k : wanted) {
    const auto it = std::find_if(all.begin(), all.end(), [k](const Problem& p) { return p.number() == k; });
    if (it == all.end()) throw std::invalid_argument(fmt::format("--problems: {} has no problem {}", path, k));
    out.push_back(*it);
  }
  return out;
}

void write_box_types_csv(std::ostream& out, const std::string& label, const std::vector<Problem>& problems) {
  io::CsvWriter w(out, {"class", "problem", "seed", "type", "length_mm", "length_vertical", "width_mm",
                        "width_vertical", "height_mm", "height_vertical", "count"});
  for (const Problem& p : problems)
    for (const BoxType& t : p.types())
      w.row(label, p.number(), p.seed(), t.id, t.dims[0], t.may_be_vertical[0], t.dims[1], t.may_be_vertical[1],
            t.dims[2], t.may_be_vertical[2], t.count);
}

}  // namespace graspack::instances
