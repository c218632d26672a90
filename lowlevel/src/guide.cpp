#include "cecbs/lowlevel/guide.hpp"

#include <algorithm>
#include <cmath>

namespace cecbs {

Vec2 Guide::at(double s) const {
  if (points.size() < 2) return points.front();
  const auto it = std::upper_bound(along.begin(), along.end(), s);
  const std::size_t k =
      std::min<std::size_t>(std::max<std::ptrdiff_t>(it - along.begin(), 1), points.size() - 1);
  const double piece = along[k] - along[k - 1];
  const double f = piece > 0.0 ? std::clamp((s - along[k - 1]) / piece, 0.0, 1.0) : 0.0;
  return points[k - 1] + f * (points[k] - points[k - 1]);
}

std::shared_ptr<const Guide> GuideCache::guide(double radius, const Vec2& start, const Vec2& goal) {
  const Vec2 size = map_.bounds.max - map_.bounds.min;
  const double r = radius + kGuideSlack * std::max({1.0, size.x(), size.y()});
  const Key key{r, start.x(), start.y(), goal.x(), goal.y()};
  std::shared_ptr<const DiskShortestPaths> graph;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = guides_.find(key); it != guides_.end()) return it->second;
    auto& g = graphs_[r];
    if (!g) g = std::make_shared<const DiskShortestPaths>(map_, r);
    graph = g;
  }
  // The query runs unlocked (DiskShortestPaths is thread-safe); two threads
  // asking for the same guide at once compute it twice, alike.
  const ShortestPath path = graph->shortest_path(start, goal);
  std::shared_ptr<Guide> out;
  if (std::isfinite(path.length)) {
    out = std::make_shared<Guide>();
    out->points = tangent_polyline(path, r, kGuideTurn);
    out->along.assign(1, 0.0);
    for (std::size_t k = 1; k < out->points.size(); ++k)
      out->along.push_back(out->along.back() + (out->points[k] - out->points[k - 1]).norm());
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  return guides_.emplace(key, std::move(out)).first->second;
}

}  // namespace cecbs
