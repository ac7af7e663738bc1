#pragma once
// The interface every packing algorithm offers the online packer: insert a
// box, report the free space. An algorithm needs only `insert(w, h) ->
// optional<Fit>`; to start from a partly filled tray, `occupy(rect)`; if it
// keeps maximal free rectangles, `free_rects()`; if it keeps something else
// worth counting (shelves, skyline segments), `free_region_count()`.
// EngineOf adapts such a class; a class of one's own may also derive from
// PackingEngine directly. Registered with register_algorithm()
// (algorithm.hpp), it runs in every experiment by name.
#include <memory>
#include <optional>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/geometry.hpp"

namespace graspack::packing {

class PackingEngine {
 public:
  virtual ~PackingEngine() = default;
  [[nodiscard]] virtual std::unique_ptr<PackingEngine> clone() const = 0;
  /// Becomes a copy of `other` in its own storage; false (and unchanged)
  /// when `other` is another algorithm. Lookahead copies the tray for each
  /// item it tries, and a copy that reuses storage allocates nothing.
  virtual bool assign_from(const PackingEngine& other) = 0;
  /// Puts a w x h box (the item with its margins; it may be turned, said in
  /// Fit::rotated) into the tray; nullopt when it fits nowhere.
  virtual std::optional<Fit> insert(Length w, Length h) = 0;
  /// Takes `r` as if a box had been inserted there; false when the algorithm
  /// cannot (its free space is not a set of rectangles any box may cut).
  virtual bool occupy(const Rect& r) = 0;
  /// The free rectangles in the algorithm's list order; empty if it keeps none.
  [[nodiscard]] virtual std::vector<Rect> free_regions() const = 0;
  /// Size of what it keeps (free rectangles, or skyline segments).
  [[nodiscard]] virtual std::size_t free_region_count() const = 0;
};

/// PackingEngine over a packer class with insert(w, h) and any of the optional members above.
template <class Packer>
class EngineOf final : public PackingEngine {
 public:
  explicit EngineOf(Packer p) : p_(std::move(p)) {}
  [[nodiscard]] std::unique_ptr<PackingEngine> clone() const override { return std::make_unique<EngineOf>(*this); }
  bool assign_from(const PackingEngine& other) override {
    const auto* same = dynamic_cast<const EngineOf*>(&other);
    if (same) p_ = same->p_;
    return same != nullptr;
  }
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
  [[nodiscard]] Packer& packer() noexcept { return p_; }

 private:
  Packer p_;
};

template <class Packer>
std::unique_ptr<PackingEngine> engine_of(Packer p) {
  return std::make_unique<EngineOf<Packer>>(std::move(p));
}

}  // namespace graspack::packing
