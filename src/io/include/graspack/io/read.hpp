#pragma once
// Reading a whole input file, guarded: every reader of graspack goes through
// here, so none blocks on a FIFO without a writer, fills memory from an
// endless device or takes a folder for a file.
//
// - A regular file is read up to `max_bytes` (its size is checked first).
// - A FIFO, pipe, terminal or character device ("-" is standard input) is
//   opened without blocking and read as data arrives; when nothing arrives
//   for input_timeout_seconds() the read fails, naming the file. Memory grows
//   with the data, never past the limit.
// - Folders, block devices and sockets are refused.
#include <cstddef>
#include <string>

namespace graspack::io {

struct ReadLimits {
  std::size_t max_bytes = std::size_t{256} << 20;  ///< larger inputs are refused
  bool text = true;                                ///< refuse NUL bytes (binary files)
};

/// The bytes of `path` ("-": standard input). Throws InputError naming the
/// path when it cannot be read, is too large, is binary where text is wanted,
/// or stays silent for input_timeout_seconds().
std::string read_input(const std::string& path, const ReadLimits& limits);

/// How long a pipe or FIFO may stay silent: 30 s, or the environment's
/// GRASPACK_INPUT_TIMEOUT (seconds, 1..86400).
[[nodiscard]] int input_timeout_seconds();

}  // namespace graspack::io
