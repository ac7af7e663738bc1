#pragma once
// A container-loading problem in the Bischoff-Ratcliff / OR-Library sense: a
// container and a list of box types with counts. Problems are immutable; only
// ProblemBuilder makes them and it checks every value, so the generator and
// every reader produce problems that obey the same rules.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace graspack::instances {

/// Upper limits on what an input may ask for, so that no file can make
/// graspack allocate without bound.
struct Limits {
  static constexpr int kMaxDimension = 1'000'000;          ///< any box or container side
  static constexpr int kMaxBoxTypes = 100'000;             ///< types per problem
  /// Boxes per problem (= items per stream): 500x the largest published
  /// instance; packing one stream this long online takes minutes, not days.
  static constexpr std::int64_t kMaxItems = 100'000;
  static constexpr int kMaxProblems = 100'000;             ///< problems per file
};

struct BoxType {
  int id = 0;                                ///< 1-based, in file order
  std::array<int, 3> dims{};                 ///< length, width, height as given
  std::array<bool, 3> may_be_vertical{};     ///< dims[j] may be placed vertically
  int count = 0;                             ///< number of boxes of this type
  [[nodiscard]] std::int64_t volume() const noexcept {
    return std::int64_t{dims[0]} * dims[1] * dims[2];
  }
};

class Problem {
 public:
  [[nodiscard]] int number() const noexcept { return number_; }
  /// The seed the published file lists (Bischoff-Ratcliff: the generator seed).
  [[nodiscard]] std::int64_t seed() const noexcept { return seed_; }
  [[nodiscard]] const std::array<int, 3>& container() const noexcept { return container_; }
  [[nodiscard]] const std::vector<BoxType>& types() const noexcept { return types_; }
  [[nodiscard]] std::int64_t box_count() const noexcept { return box_count_; }
  [[nodiscard]] std::int64_t box_volume() const noexcept { return box_volume_; }
  [[nodiscard]] std::int64_t container_volume() const noexcept {
    return std::int64_t{container_[0]} * container_[1] * container_[2];
  }

 private:
  friend class ProblemBuilder;
  Problem() = default;
  int number_ = 0;
  std::int64_t seed_ = 0;
  std::array<int, 3> container_{};
  std::vector<BoxType> types_;
  std::int64_t box_count_ = 0;
  std::int64_t box_volume_ = 0;
};

/// Builds a Problem; build() throws std::invalid_argument naming the bad value
/// (readers rethrow it with the file and line).
class ProblemBuilder {
 public:
  ProblemBuilder& number(int n);
  ProblemBuilder& seed(std::int64_t s);
  ProblemBuilder& container(int length, int width, int height);
  /// Appends a box type; its id is its 1-based position.
  ProblemBuilder& add_box_type(std::array<int, 3> dims, std::array<bool, 3> may_be_vertical, int count);
  [[nodiscard]] Problem build() const;

 private:
  Problem p_;
};

/// Checks one box type on its own; returns an empty string when fine, else the problem.
std::string check_box_type(const BoxType& t);

}  // namespace graspack::instances
