// Packs Bischoff-Ratcliff BR3 problem 1 online with the paper's bestfitDist
// objective and the default gripper's regrasp margins, then checks the layout
// exactly. Prints "placed N of M, density D, valid".
#include <graspack/instances/br_generator.hpp>
#include <graspack/instances/stream.hpp>
#include <graspack/packing/online_packer.hpp>
#include <graspack/validation/packing_adapter.hpp>
#include <graspack/validation/validator.hpp>

#include <cstdio>

int main() {
  using namespace graspack;
  const instances::ItemStream s =
      instances::make_stream(instances::generate_br_problem(3, 1), "BR3", instances::StreamOrder::shuffled);
  std::vector<packing::ItemBox> items;
  for (const auto& it : s.items) items.push_back({it.length_um, it.width_um});
  packing::PackParameters params;
  params.algorithm = packing::Algorithm::named("bestfitDist");
  params.margins = packing::Margins{8, 2, 0};  // jaw 8 mm, clearance 2 mm, no safety margin
  const packing::Layout layout = packing::pack_stream(s.tray_length_um, s.tray_width_um, items, params, false);
  const validation::Report report = validation::validate(validation::from_layout(layout));
  std::size_t placed = 0;
  for (const auto& p : layout.placements) placed += p.has_value();
  std::printf("placed %zu of %zu, density %.4f, %s\n", placed, items.size(), report.density,
              report.valid() ? "valid" : "INVALID");
  return report.valid() && placed > 0 ? 0 : 1;
}
