#include "graspack/instances/problem.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace graspack::instances {

ProblemBuilder& ProblemBuilder::number(int n) {
  p_.number_ = n;
  return *this;
}
ProblemBuilder& ProblemBuilder::seed(std::int64_t s) {
  p_.seed_ = s;
  return *this;
}
ProblemBuilder& ProblemBuilder::container(int length, int width, int height) {
  p_.container_ = {length, width, height};
  return *this;
}
ProblemBuilder& ProblemBuilder::add_box_type(std::array<int, 3> dims, std::array<bool, 3> may_be_vertical, int count) {
  BoxType t;
  t.id = static_cast<int>(p_.types_.size()) + 1;
  t.dims = dims;
  t.may_be_vertical = may_be_vertical;
  t.count = count;
  p_.types_.push_back(t);
  return *this;
}

std::string check_box_type(const BoxType& t) {
  for (int j = 0; j < 3; ++j)
    if (t.dims[j] <= 0 || t.dims[j] > Limits::kMaxDimension)
      return fmt::format("box type {}: dimension {} is {}, expected 1..{}", t.id, j + 1, t.dims[j], Limits::kMaxDimension);
  if (!t.may_be_vertical[0] && !t.may_be_vertical[1] && !t.may_be_vertical[2])
    return fmt::format("box type {}: no dimension may be vertical, so the box has no resting orientation", t.id);
  if (t.count <= 0 || t.count > Limits::kMaxItems)
    return fmt::format("box type {}: count is {}, expected 1..{}", t.id, t.count, Limits::kMaxItems);
  return {};
}

Problem ProblemBuilder::build() const {
  Problem p = p_;
  if (p.number_ < 1) throw std::invalid_argument(fmt::format("problem number {} is not positive", p.number_));
  if (p.seed_ < 0) throw std::invalid_argument(fmt::format("problem {}: seed {} is negative", p.number_, p.seed_));
  for (int j = 0; j < 3; ++j)
    if (p.container_[j] <= 0 || p.container_[j] > Limits::kMaxDimension)
      throw std::invalid_argument(fmt::format("problem {}: container dimension {} is {}, expected 1..{}", p.number_,
                                              j + 1, p.container_[j], Limits::kMaxDimension));
  if (p.types_.empty()) throw std::invalid_argument(fmt::format("problem {}: no box types", p.number_));
  if (p.types_.size() > static_cast<std::size_t>(Limits::kMaxBoxTypes))
    throw std::invalid_argument(fmt::format("problem {}: {} box types, more than the limit {}", p.number_,
                                            p.types_.size(), Limits::kMaxBoxTypes));
  p.box_count_ = 0;
  p.box_volume_ = 0;
  for (const BoxType& t : p.types_) {
    if (std::string why = check_box_type(t); !why.empty())
      throw std::invalid_argument(fmt::format("problem {}: {}", p.number_, why));
    p.box_count_ += t.count;
    if (p.box_count_ > Limits::kMaxItems) break;  // refused below, before a product can overflow
    decltype(p.box_volume_) v = 0;
    if (__builtin_mul_overflow(t.volume(), static_cast<decltype(p.box_volume_)>(t.count), &v) ||
        __builtin_add_overflow(p.box_volume_, v, &p.box_volume_))
      throw std::invalid_argument(fmt::format("problem {}: the boxes' total volume is too large to count", p.number_));
  }
  if (p.box_count_ > Limits::kMaxItems)
    throw std::invalid_argument(fmt::format("problem {}: {} boxes in all, more than the limit {}", p.number_,
                                            p.box_count_, Limits::kMaxItems));
  return p;
}

}  // namespace graspack::instances
