#pragma once
// Plain integer geometry for the packers. Lengths are integer micrometres so
// that every sum and comparison is exact (margins like 2.5 mm stay exact, and
// the exact validator sees the very numbers the packer used).
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace graspack::packing {

/// Integer micrometres (1 mm = 1000).
using Length = std::int64_t;
/// Square micrometres.
using Area = std::int64_t;

inline constexpr Length kPerMm = 1000;
/// The largest side graspack accepts (1 km): keeps squared distances in int64.
inline constexpr Length kMaxLength = Length{1'000'000} * kPerMm;

/// Millimetres to micrometres, rounded to the nearest; throws on NaN,
/// infinities and values beyond kMaxLength.
inline Length from_mm(double mm) {
  if (!std::isfinite(mm) || std::fabs(mm) * kPerMm > static_cast<double>(kMaxLength))
    throw std::invalid_argument("length is not a finite number of millimetres within 1 km");
  return static_cast<Length>(std::llround(mm * kPerMm));
}
inline constexpr double to_mm(Length l) { return static_cast<double>(l) / kPerMm; }

/// Throws std::invalid_argument unless both tray sides lie in (0, kMaxLength].
inline void check_tray(Length w, Length h) {
  if (w <= 0 || h <= 0 || w > kMaxLength || h > kMaxLength)
    throw std::invalid_argument("tray sides must be positive and at most 1 km");
}

/// Axis-aligned rectangle [x, x + w] x [y, y + h], w, h >= 0.
struct Rect {
  Length x = 0, y = 0, w = 0, h = 0;
  [[nodiscard]] constexpr Length x1() const noexcept { return x + w; }
  [[nodiscard]] constexpr Length y1() const noexcept { return y + h; }
  [[nodiscard]] constexpr Area area() const noexcept { return w * h; }
  [[nodiscard]] constexpr bool empty() const noexcept { return w <= 0 || h <= 0; }
  /// Interiors intersect (touching edges do not count).
  [[nodiscard]] constexpr bool overlaps(const Rect& o) const noexcept {
    return x < o.x1() && o.x < x1() && y < o.y1() && o.y < y1();
  }
  [[nodiscard]] constexpr bool contains(const Rect& o) const noexcept {
    return x <= o.x && y <= o.y && o.x1() <= x1() && o.y1() <= y1();
  }
  friend constexpr bool operator==(const Rect&, const Rect&) = default;
};

/// Seeded order among exact ties (PackParameters::tie_seed): candidates that
/// an algorithm's rule ranks equal are taken in the order of this hash of the
/// candidate (its rectangle and a variant such as the rotation) instead of
/// the order the algorithm happens to keep its lists in. Seed 0 is not used:
/// it means list order.
inline std::uint64_t tie_rank(std::uint64_t seed, const Rect& r, std::uint64_t variant) noexcept {
  // SplitMix64's finaliser over the fields, chained: portable and cheap.
  const auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  std::uint64_t h = mix(seed + 0x9e3779b97f4a7c15ull);
  for (const std::uint64_t v : {static_cast<std::uint64_t>(r.x), static_cast<std::uint64_t>(r.y),
                                static_cast<std::uint64_t>(r.w), static_cast<std::uint64_t>(r.h), variant})
    h = mix(h ^ (v + 0x9e3779b97f4a7c15ull));
  return h;
}

}  // namespace graspack::packing
