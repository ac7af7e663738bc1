#pragma once
// Skyline bottom-left online packing (Jylänki 2010), graspack's own
// implementation. Keeps only the skyline (no waste map), so space under
// overhangs is lost; that is the classic behaviour the baseline stands for.
#include <optional>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"  // Fit
#include "graspack/packing/geometry.hpp"

namespace graspack::packing {

class SkylinePacker {
 public:
  /// `tie_seed` 0: of equal (top, segment width) the leftmost wins; otherwise
  /// the one tie_rank(tie_seed, box, rotation) ranks first.
  SkylinePacker(Length tray_w, Length tray_h, std::uint64_t tie_seed = 0);
  std::optional<Fit> insert(Length w, Length h);
  struct Segment {
    Length x, y, w;  ///< the skyline is at height y over [x, x + w]
  };
  [[nodiscard]] const std::vector<Segment>& skyline() const noexcept { return sky_; }

 private:
  /// Height at which a w-wide box starting at segment i rests, or -1 when it cannot.
  [[nodiscard]] Length rest_height(std::size_t i, Length w, Length h) const;
  void add_level(std::size_t i, const Rect& box);

  Length tray_w_, tray_h_;
  std::uint64_t tie_seed_;
  std::vector<Segment> sky_;
};

}  // namespace graspack::packing
