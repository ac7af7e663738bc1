// thpack instance files (Bischoff-Ratcliff / OR-Library format).
#include "fuzz_common.hpp"
#include "graspack/instances/thpack.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspack;
  return fuzz::accept_user_errors([&] {
    const auto problems = instances::read_thpack(io::TextFile::from_string("fuzz.txt", fuzz::text_of(data, size)));
    for (const auto& p : problems)
      if (p.types().empty() || p.box_count() <= 0) throw std::logic_error("a problem without box types was accepted");
  });
}
