#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "box_sweep_internal.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

bool meet(const Rect& p, const Rect& q) {
  return p.min.x() <= q.max.x() && q.min.x() <= p.max.x() && p.min.y() <= q.max.y() && q.min.y() <= p.max.y();
}

// Boxes with corners on a coarse lattice, so that many touch exactly.
std::vector<Rect> random_boxes(Rng& rng, int n, double spread_x, double spread_y) {
  std::vector<Rect> out;
  for (int k = 0; k < n; ++k) {
    const Vec2 lo(std::floor(uniform(rng, 0.0, spread_x)), std::floor(uniform(rng, 0.0, spread_y)));
    out.push_back({lo, lo + Vec2(std::floor(uniform(rng, 0.0, 4.0)), std::floor(uniform(rng, 0.0, 4.0)))});
  }
  return out;
}

}  // namespace

TEST_CASE("meeting_boxes finds exactly the pairs that every-pair comparison finds", "[box_sweep]") {
  Rng rng(5);
  for (const auto& [sx, sy] : {std::pair{100.0, 10.0}, std::pair{10.0, 100.0}, std::pair{20.0, 20.0}}) {
    INFO("spread " << sx << " x " << sy);
    const std::vector<Rect> a = random_boxes(rng, 300, sx, sy);
    const std::vector<Rect> b = random_boxes(rng, 200, sx, sy);
    Pairs cross, self;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j)
        if (meet(a[i], b[j])) cross.emplace_back(i, j);
    for (std::size_t j = 0; j < a.size(); ++j)
      for (std::size_t i = 0; i < j; ++i)
        if (meet(a[i], a[j])) self.emplace_back(i, j);
    REQUIRE_FALSE(cross.empty());
    REQUIRE_FALSE(self.empty());
    CHECK(detail::meeting_boxes(a, b, false) == cross);  // by i, then j
    CHECK(detail::meeting_boxes(a, {}, true) == self);   // by j, then i
  }
}

TEST_CASE("meeting_boxes leaves out boxes with a non-finite corner", "[box_sweep]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Rect> a{{Vec2(0, 0), Vec2(2, 2)}, {Vec2(nan, 0), Vec2(1, 1)}, {Vec2(1, 1), Vec2(3, 3)}};
  CHECK(detail::meeting_boxes(a, {}, true) == Pairs{{0, 2}});
  CHECK(detail::meeting_boxes(a, {{Vec2(2, 2), Vec2(5, 5)}}, false) == Pairs{{0, 0}, {2, 0}});
}
