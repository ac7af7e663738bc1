// Packs three boxes into a 300 x 200 mm tray with the paper's bestfitDist
// objective and the default gripper's regrasp margins. Prints "placed N of 3".
// C++20 comes with the target (cxx_std_20 is a public compile feature).
#include <graspack/packing/online_packer.hpp>

#include <cstdio>

int main() {
  using namespace graspack::packing;
  PackParameters params;
  params.margins = Margins{8, 2, 0};  // jaw 8 mm, clearance 2 mm, no safety margin
  OnlinePacker packer(from_mm(300), from_mm(200), params);
  int placed = 0;
  for (const double mm : {120.0, 95.5, 40.0}) placed += packer.place(from_mm(mm), from_mm(60)).has_value();
  std::printf("placed %d of 3\n", placed);
  return placed == 3 ? 0 : 1;
}
