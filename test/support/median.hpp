#pragma once
// The median of a sample (0 for none), for the benchmarks' reports.

#include <algorithm>
#include <vector>

namespace cecbs::test {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace cecbs::test
