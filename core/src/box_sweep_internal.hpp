#pragma once
// Private to core: the pairs of axis-aligned boxes that meet, by sort and sweep,
// for the scenario checks (scenario_check.cpp), which would otherwise compare
// every agent with every agent and every obstacle.

#include <cstddef>
#include <utility>
#include <vector>

#include "cecbs/core/geometry.hpp"

namespace cecbs::detail {

// The index pairs (i, j) of boxes a[i] and b[j] whose closed boxes meet
// (touching counts), sorted by i, then j. With `self`, `b` is ignored and the
// pairs are those of `a` with itself, i < j, sorted by j, then i. Boxes with a
// non-finite corner are left out. The sweep runs along the axis on which the
// boxes' centres spread the most: O(n log n + pairs + k), where k counts the
// pairs that meet on that axis alone (near-linear unless many boxes share one
// stretch of both axes).
std::vector<std::pair<std::size_t, std::size_t>> meeting_boxes(const std::vector<Rect>& a,
                                                               const std::vector<Rect>& b, bool self);

}  // namespace cecbs::detail
