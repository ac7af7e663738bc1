#pragma once
// The interface every packing algorithm offers the online packer (private to
// the packing module): insert a box, report the free space. A new algorithm
// needs only `insert(w, h) -> optional<Fit>`; to start from a partly filled
// tray, `occupy(rect)`; if it keeps maximal free rectangles, `free_rects()`; if it keeps something else worth counting
// (shelves, skyline segments), `free_region_count()`. EngineOf adapts it.
#include <memory>
#include <optional>
#include <vector>

#include "graspack/packing/algorithm.hpp"
#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/geometry.hpp"

namespace graspack::packing::detail {

class Engine {
 public:
  virtual ~Engine() = default;
  [[nodiscard]] virtual std::unique_ptr<Engine> clone() const = 0;
  virtual std::optional<Fit> insert(Length w, Length h) = 0;
  /// Takes `r` as if a box had been inserted there; false when the algorithm
  /// cannot (its free space is not a set of rectangles any box may cut).
  virtual bool occupy(const Rect& r) = 0;
  /// The free rectangles in the algorithm's list order; empty if it keeps none.
  [[nodiscard]] virtual std::vector<Rect> free_regions() const = 0;
  /// Size of what it keeps (free rectangles, or skyline segments).
  [[nodiscard]] virtual std::size_t free_region_count() const = 0;
};

template <class Packer>
class EngineOf final : public Engine {
 public:
  explicit EngineOf(Packer p) : p_(std::move(p)) {}
  [[nodiscard]] std::unique_ptr<Engine> clone() const override { return std::make_unique<EngineOf>(*this); }
  std::optional<Fit> insert(Length w, Length h) override { return p_.insert(w, h); }
  bool occupy(const Rect& r) override {
    if constexpr (requires { p_.occupy(r); }) {
      p_.occupy(r);
      return true;
    } else {
      return false;
    }
  }
  [[nodiscard]] std::vector<Rect> free_regions() const override {
    if constexpr (requires { p_.list_rects(); }) {
      return p_.list_rects();  // stored in another order than the list's
    } else if constexpr (requires { p_.free_rects(); }) {
      return p_.free_rects();
    } else if constexpr (requires { p_.regions(); }) {
      std::vector<Rect> out;
      for (const auto& r : p_.regions()) out.push_back(r.rect);
      return out;
    } else {
      return {};
    }
  }
  [[nodiscard]] std::size_t free_region_count() const override {
    if constexpr (requires { p_.free_region_count(); }) return p_.free_region_count();
    else if constexpr (requires { p_.free_rects(); }) return p_.free_rects().size();
    else if constexpr (requires { p_.regions(); }) return p_.regions().size();
    else if constexpr (requires { p_.skyline(); }) return p_.skyline().size();
    else return 0;
  }

 private:
  Packer p_;
};

/// The registered algorithm's engine for a w x h tray.
std::unique_ptr<Engine> make_engine(Algorithm a, Length w, Length h, SplitRule split, std::uint64_t tie_seed);

}  // namespace graspack::packing::detail
