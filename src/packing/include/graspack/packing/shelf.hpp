#pragma once
// Shelf first fit, the oldest online rectangle-packing idea (Coffman, Garey,
// Johnson & Tarjan 1980; Jylänki 2010, "A thousand ways to pack the bin",
// section 2): the tray is cut into horizontal shelves, each as high as the
// item that opened it; an item goes onto the first shelf where it fits, turned
// so it takes the least shelf length, or opens a new shelf lying flat (short
// side up). Space above items lower than their shelf is lost, so it packs
// less densely than free-rectangle methods; it is the floor they must beat.
// graspack's own implementation.
#include <optional>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"  // Fit
#include "graspack/packing/geometry.hpp"

namespace graspack::packing {

class ShelfPacker {
 public:
  ShelfPacker(Length tray_w, Length tray_h);
  /// Places a w x h box (or h x w); nullopt when no shelf and no new shelf holds it.
  std::optional<Fit> insert(Length w, Length h);
  struct Shelf {
    Length y = 0, height = 0, used = 0;  ///< bottom, height, length taken from the left
  };
  [[nodiscard]] const std::vector<Shelf>& shelves() const noexcept { return shelves_; }
  /// Shelves kept (the online packer reports it as its free-region count).
  [[nodiscard]] std::size_t free_region_count() const noexcept { return shelves_.size(); }

 private:
  Length tray_w_, tray_h_;
  std::vector<Shelf> shelves_;
};

}  // namespace graspack::packing
