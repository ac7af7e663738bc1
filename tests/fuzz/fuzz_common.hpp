#pragma once
// Shared by the fuzz targets: run a reader on the input and let only the
// errors graspack reports to users (one line, exit 2) pass.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "graspack/io/error.hpp"

namespace graspack::fuzz {

template <typename F>
int accept_user_errors(F&& read) {
  try {
    read();
  } catch (const io::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace graspack::fuzz
