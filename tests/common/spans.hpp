// A shape's arrays are spans into its block; GoogleTest compares vectors.
#pragma once

#include <span>
#include <type_traits>
#include <vector>

namespace ballast::test {

template <typename T, size_t N>
std::vector<std::remove_const_t<T>> vec(std::span<T, N> s) {
  return {s.begin(), s.end()};
}

}  // namespace ballast::test
