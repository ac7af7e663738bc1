#include "graspack/instances/br_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <stdexcept>

#include "graspack/core/prng.hpp"

namespace graspack::instances {

int BrClass::parse(std::string_view name) {
  std::string_view digits = name;
  if (digits.size() >= 2 && std::toupper(static_cast<unsigned char>(digits[0])) == 'B' &&
      std::toupper(static_cast<unsigned char>(digits[1])) == 'R')
    digits.remove_prefix(2);
  int value = -1;
  if (!digits.empty() && digits.size() <= 2 && std::all_of(digits.begin(), digits.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) != 0;
      }))
    value = std::stoi(std::string(digits));
  if (value < kFirst || value > kLast)
    throw std::invalid_argument(fmt::format("unknown instance class '{}': expected BR0..BR15", name));
  return value;
}

Problem generate_br_problem(int br_class, int problem) {
  if (br_class < BrClass::kFirst || br_class > BrClass::kLast)
    throw std::invalid_argument(fmt::format("class BR{} does not exist: expected BR0..BR15", br_class));
  if (problem < 1 || problem > BrClass::kProblems)
    throw std::invalid_argument(fmt::format("problem {} does not exist: expected 1..{}", problem, BrClass::kProblems));

  const std::int64_t seed = BrClass::seed_of(problem);
  core::ParkMiller rng(seed);
  for (int i = 0; i < BrClass::kDiscardedDraws; ++i) rng.next();

  const int n = BrClass::kBoxTypes[static_cast<std::size_t>(br_class)];
  std::vector<BoxType> types(static_cast<std::size_t>(n));
  for (BoxType& t : types) {
    for (std::size_t j = 0; j < 3; ++j) {
      const int span = BrClass::kMaxDim[j] - BrClass::kMinDim[j] + 1;
      t.dims[j] = BrClass::kMinDim[j] + static_cast<int>(rng.uniform() * span);
    }
    std::sort(t.dims.begin(), t.dims.end(), std::greater<>());
    // A side may stand vertically unless the box would then be too unstable:
    // the rule of the published generator is "shorter than twice the smallest side".
    for (std::size_t j = 0; j < 3; ++j) t.may_be_vertical[j] = t.dims[j] < 2 * t.dims[2];
    t.count = 1;
  }

  const std::int64_t capacity = std::int64_t{BrClass::kContainer[0]} * BrClass::kContainer[1] * BrClass::kContainer[2];
  std::int64_t loaded = 0;
  for (const BoxType& t : types) loaded += t.volume();
  // Add boxes of randomly drawn types until the drawn type would overflow the
  // container's volume; the published generator stops there rather than
  // trying another type.
  while (true) {
    const auto k = static_cast<std::size_t>(rng.uniform() * n);
    if (capacity < loaded + types[k].volume()) break;
    types[k].count += 1;
    loaded += types[k].volume();
  }

  ProblemBuilder b;
  b.number(problem).seed(seed).container(BrClass::kContainer[0], BrClass::kContainer[1], BrClass::kContainer[2]);
  for (const BoxType& t : types) b.add_box_type(t.dims, t.may_be_vertical, t.count);
  return b.build();
}

}  // namespace graspack::instances
