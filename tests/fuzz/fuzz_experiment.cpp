// Experiment definitions (TOML, graspack run FILE). The item streams a pack
// experiment names are not generated here: that is the generator's work (tested
// against the published files), and it would cost milliseconds per input.
#include "graspack/experiment/definition.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspack;
  if (size > (std::size_t{1} << 20)) return 0;  // graspack run reads at most 1 MiB
  return fuzz::accept_user_errors([&] { (void)experiment::parse_experiment(fuzz::text_of(data, size), "fuzz.toml", false); });
}
