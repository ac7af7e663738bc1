#pragma once
// Portable pseudo-random generators: their output is fixed by this header, not
// by the standard library, so streams and scenes are identical everywhere.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string_view>

namespace graspack::core {

/// Park & Miller's "minimal standard" generator, x <- 16807 x mod (2^31 - 1),
/// as used by Bischoff & Ratcliff (1995) to generate their instances.
class ParkMiller {
 public:
  static constexpr std::uint32_t kModulus = 2147483647u;  // 2^31 - 1
  static constexpr std::uint32_t kMultiplier = 16807u;

  /// `seed` must lie in [1, 2^31 - 2]; 0 and the modulus are fixed points.
  explicit ParkMiller(std::int64_t seed) {
    if (seed < 1 || seed >= static_cast<std::int64_t>(kModulus))
      throw std::invalid_argument("Park-Miller seed must lie in [1, 2^31-2]");
    state_ = static_cast<std::uint32_t>(seed);
  }
  /// Advances the state and returns it (the first value from seed s is 16807 s mod M).
  std::uint32_t next() noexcept {
    // The 64-bit product cannot overflow: 16807 * (2^31 - 2) < 2^46.
    state_ = static_cast<std::uint32_t>((std::uint64_t{kMultiplier} * state_) % kModulus);
    return state_;
  }
  /// Advances and returns state / (2^31 - 1), a double in (0, 1).
  double uniform() noexcept { return static_cast<double>(next()) / static_cast<double>(kModulus); }
  [[nodiscard]] std::uint32_t state() const noexcept { return state_; }

 private:
  std::uint32_t state_;
};

/// SplitMix64 (Steele, Lea & Flood 2014): a small, fast, well-mixed 64-bit
/// generator; graspack's own source of randomness for shuffles and scenes.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}
  std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// Unbiased integer in [0, n) by rejection (n > 0).
  std::uint64_t below(std::uint64_t n) noexcept {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    while (true) {
      const std::uint64_t r = next();
      if (r >= threshold) return r % n;
    }
  }
  /// Double in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

/// A standard normal deviate (Box-Muller on graspack's own generator, so
/// images carry the same noise on every platform).
inline double standard_normal(SplitMix64& rng) noexcept {
  const double u1 = std::max(rng.uniform(), 1e-300), u2 = rng.uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.14159265358979323846 * u2);
}

/// FNV-1a over bytes: a portable hash for turning labels into seeds.
constexpr std::uint64_t fnv1a64(std::string_view s) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

/// Mixes several values into one seed (each step is a SplitMix64 finaliser).
inline std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) noexcept {
  SplitMix64 g(a ^ (b + 0x9e3779b97f4a7c15ull + (a << 6) + (a >> 2)));
  return g.next();
}

}  // namespace graspack::core
