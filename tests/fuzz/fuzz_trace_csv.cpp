// Layout trace CSV (graspack pack --trace), optionally followed by a form feed
// and a free-regions CSV (--regions), as `graspack validate` reads them.
#include "fuzz_common.hpp"
#include "graspack/packing/layout_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspack;
  return fuzz::accept_user_errors([&] {
    const std::string text = fuzz::text_of(data, size);
    const auto ff = text.find('\f');
    std::optional<io::TextFile> regions;
    if (ff != std::string::npos) regions = io::TextFile::from_string("regions.csv", text.substr(ff + 1));
    const auto layouts =
        packing::read_layouts(io::TextFile::from_string("trace.csv", text.substr(0, ff)), std::move(regions));
    for (const auto& l : layouts)
      if (l.tray_w <= 0 || l.tray_h <= 0) throw std::logic_error("a layout without a tray was accepted");
  });
}
