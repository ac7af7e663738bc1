#pragma once
// The metadata sidecar beside every result file (NAME.meta.json): what was
// built with what (buildinfo.hpp), the command line, the machine, the time.
#include <string>

#include "graspack/io/atomic_file.hpp"
#include <vector>

namespace graspack::runner {

/// The metadata sidecar written beside every result CSV (NAME.meta.json).
std::string metadata_json(const std::string& experiment, const std::string& config_file, int threads,
                          double wall_seconds);
std::string metadata_path(const std::string& csv_path);
/// The sidecar of a command's CSV output: metadata_path(csv), or "" when the
/// CSV goes to standard output or a device (nothing to sit beside).
std::string sidecar_for(const std::string& csv_path);
/// Queues sidecar_for(csv_path) (if any) of a one-shot command's CSV with the
/// command's other outputs.
void add_sidecar(io::OutputSet& outputs, const std::string& csv_path, const std::string& what, double wall_seconds);
/// The command line recorded in every sidecar (set once by main).
void set_command_line(std::vector<std::string> argv);
[[nodiscard]] const std::vector<std::string>& command_line();

}  // namespace graspack::runner
