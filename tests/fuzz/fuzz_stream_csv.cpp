// Item-stream CSV files (graspack generate --stream), read for a 587 x 233 mm tray.
#include "fuzz_common.hpp"
#include "graspack/instances/stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspack;
  return fuzz::accept_user_errors([&] {
    const auto streams =
        instances::read_stream_csv(io::TextFile::from_string("fuzz.csv", fuzz::text_of(data, size)), 587, 233);
    for (const auto& s : streams)
      for (const auto& it : s.items)
        if (!(it.length_um > 0 && it.width_um > 0)) throw std::logic_error("an item without area was accepted");
  });
}
