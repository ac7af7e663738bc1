#pragma once
// The OR-Library "thpack" format (Bischoff-Ratcliff files thpack1..7):
//   P
//   per problem:  p seed / L W H / n / n lines "i len f wid f hgt f count"
// where each f is 1 when the preceding side may stand vertically.
#include <ostream>
#include <string>
#include <vector>

#include "graspack/instances/problem.hpp"
#include "graspack/io/text.hpp"

namespace graspack::instances {

/// Reads every problem of a thpack file. Copes with CRLF, tabs, runs of
/// spaces, blank lines and a missing final newline. Throws io::InputError
/// with file, line and what was expected on malformed input.
std::vector<Problem> read_thpack(const io::TextFile& file);
std::vector<Problem> read_thpack_file(const std::string& path);
/// The problems numbered `wanted` (in that order) of a thpack file; throws
/// std::invalid_argument naming the file and the first number it lacks.
std::vector<Problem> read_thpack_problems(const std::string& path, const std::vector<int>& wanted);

/// Writes problems in the layout of the published files (leading space,
/// single spaces), so a generated file is byte-identical to the published one.
void write_thpack(std::ostream& out, const std::vector<Problem>& problems);
/// Writes problems as a tidy CSV: one row per box type, labelled `label`.
void write_box_types_csv(std::ostream& out, const std::string& label, const std::vector<Problem>& problems);

}  // namespace graspack::instances
