#pragma once
// YAML text whose aliases expand exponentially, for the tests of the readers'
// alias budget (core/input_limits.hpp).

#include <string>

namespace cecbs::test {

// Map entries `  l0: &l0 [1, ... 1]` (ten ones), then `  lk: &lk [*l(k-1) x 10]`
// for k = 1 .. levels: a few dozen bytes a level, and lk expands to 10^(k+1) numbers.
inline std::string nested_aliases(int levels) {
  std::string out = "  l0: &l0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int k = 1; k <= levels; ++k) {
    const std::string prev = "*l" + std::to_string(k - 1);
    out += "  l" + std::to_string(k) + ": &l" + std::to_string(k) + " [" + prev;
    for (int c = 1; c < 10; ++c) out += ", " + prev;
    out += "]\n";
  }
  return out;
}

}  // namespace cecbs::test
