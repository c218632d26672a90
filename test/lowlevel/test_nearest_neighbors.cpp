#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "cecbs/core/random.hpp"

#include "nearest_neighbors.hpp"

using namespace cecbs;

namespace {

const Rect kRegion{{0.0, 0.0}, {540.0, 540.0}};

// The ids, sorted; each reported squared distance checked against the points.
std::vector<std::size_t> ids(const std::vector<Neighbor>& v, const Vec2& q, const std::vector<Vec2>& pts) {
  std::vector<std::size_t> out;
  for (const Neighbor& n : v) {
    CHECK(n.dist2 == (pts[n.id] - q).squaredNorm());
    out.push_back(n.id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Grows all three structures with the same points and compares every query
// against the linear scan. Points come as a tree would grow them: a cluster
// around the start first, then the whole region, plus a few outside it.
void compare_on(NeighborsKind kind, std::uint64_t seed) {
  Rng rng(seed);
  std::unique_ptr<NearestNeighbors> nn = make_nearest_neighbors(kind, kRegion, 15.0);
  BruteForceNeighbors ref;
  std::vector<Neighbor> got;
  std::vector<Neighbor> want;
  std::vector<Vec2> pts;
  for (int i = 0; i < 3000; ++i) {
    Vec2 p;
    if (i < 300) {
      p = Vec2(uniform(rng, 10.0, 60.0), uniform(rng, 10.0, 60.0));
    } else if (i % 500 == 0) {
      p = Vec2(uniform(rng, -100.0, 640.0), uniform(rng, -100.0, 640.0));  // may leave the region
    } else {
      p = Vec2(uniform(rng, 0.0, 540.0), uniform(rng, 0.0, 540.0));
    }
    nn->add(p);
    ref.add(p);
    pts.push_back(p);
    REQUIRE(nn->size() == ref.size());
    if (i % 7 != 0) continue;
    const Vec2 q(uniform(rng, -50.0, 590.0), uniform(rng, -50.0, 590.0));
    const std::size_t a = nn->nearest(q);
    const std::size_t b = ref.nearest(q);
    REQUIRE(a < pts.size());
    // On an exact tie either point is right: compare distances.
    CHECK((pts[a] - q).squaredNorm() == (pts[b] - q).squaredNorm());
    const double r = uniform(rng, 0.0, 45.0);
    nn->within(q, r, got);
    ref.within(q, r, want);
    REQUIRE(ids(got, q, pts) == ids(want, q, pts));
  }
}

}  // namespace

TEST_CASE("bucket grid answers like the linear scan", "[nearest_neighbors]") {
  compare_on(NeighborsKind::BucketGrid, 1);
  compare_on(NeighborsKind::BucketGrid, 2);
}

TEST_CASE("kd-tree answers like the linear scan", "[nearest_neighbors]") {
  compare_on(NeighborsKind::KdTree, 3);
}

// Radius queries are inclusive in every implementation.
//   query q = (100,100); points q, q + (3,0) at distance 3, q + (3,4) at exactly 5.
TEST_CASE("radius queries include points at exactly the radius", "[nearest_neighbors]") {
  for (NeighborsKind kind : {NeighborsKind::BucketGrid, NeighborsKind::KdTree, NeighborsKind::BruteForce}) {
    std::unique_ptr<NearestNeighbors> nn = make_nearest_neighbors(kind, kRegion, 10.0);
    const std::vector<Vec2> pts{{100, 100}, {103, 100}, {103, 104}};
    for (const Vec2& p : pts) nn->add(p);
    std::vector<Neighbor> out;
    nn->within({100, 100}, 5.0, out);
    CHECK(ids(out, {100, 100}, pts) == std::vector<std::size_t>{0, 1, 2});
    nn->within({100, 100}, 4.999, out);
    CHECK(ids(out, {100, 100}, pts) == std::vector<std::size_t>{0, 1});
    CHECK(nn->nearest({103, 103}) == 2);
    nn->clear();
    CHECK(nn->size() == 0);
    CHECK_THROWS_AS(nn->nearest({0, 0}), std::logic_error);
    nn->add({1, 1});
    CHECK(nn->nearest({500, 500}) == 0);
  }
}

TEST_CASE("bad grid parameters are named in the error", "[nearest_neighbors]") {
  CHECK_THROWS_WITH(BucketGridNeighbors(kRegion, 0.0),
                    "BucketGridNeighbors: cell must be finite and > 0 (got 0)");
  CHECK_THROWS_WITH(BucketGridNeighbors(Rect{{1, 0}, {0, 1}}, 1.0),
                    "BucketGridNeighbors: region must be finite with min <= max (got [1, 0] x [0, 1])");
  CHECK_THROWS_WITH(BruteForceNeighbors().nearest({0, 0}), "BruteForceNeighbors::nearest: the set is empty");
  CHECK(to_string(NeighborsKind::KdTree) == "kd-tree");
  CHECK(make_nearest_neighbors(NeighborsKind::BucketGrid, kRegion, 5.0)->name() == "bucket-grid");
}
