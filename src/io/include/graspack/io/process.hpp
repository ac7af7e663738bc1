#pragma once
// Child processes without a shell: the arguments go to the program as they
// are, so no user string (a --results path, say) is ever parsed by /bin/sh.
#include <string>
#include <vector>

namespace graspack::io {

/// Runs argv[0] (looked up on PATH) with the arguments, waits, and returns
/// its exit code (128 + signal when killed, 127 when it cannot be started).
/// `quiet` sends its standard output and error to /dev/null; a non-empty
/// `cwd` is the child's working directory (POV-Ray, say, writes only below it).
int run_program(const std::vector<std::string>& argv, bool quiet = false, const std::string& cwd = "");

}  // namespace graspack::io
