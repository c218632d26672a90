#include "rrt_star.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "rrt_star_search.hpp"
#include "si_rrt_star_search.hpp"

namespace cecbs {

double free_space_area(const Map& map, double radius) {
  const Vec2 g(radius, radius);
  const Rect free{map.bounds.min + g, map.bounds.max - g};
  if (!(free.min.x() < free.max.x() && free.min.y() < free.max.y())) return 0.0;
  // The grown obstacles clipped to the centre's region; their union's area by
  // coordinate compression (the cells between consecutive edges are either
  // inside some box or outside all of them).
  std::vector<Rect> boxes;
  std::vector<double> xs{free.min.x(), free.max.x()};
  std::vector<double> ys{free.min.y(), free.max.y()};
  for (const Obstacle& obstacle : map.obstacles) {
    const Rect o = obstacle.bounding_box();
    const Rect b{(o.min - g).cwiseMax(free.min), (o.max + g).cwiseMin(free.max)};
    if (!(b.min.x() < b.max.x() && b.min.y() < b.max.y())) continue;
    boxes.push_back(b);
    xs.insert(xs.end(), {b.min.x(), b.max.x()});
    ys.insert(ys.end(), {b.min.y(), b.max.y()});
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  double covered = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const Vec2 mid(0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]));
      const bool in = std::any_of(boxes.begin(), boxes.end(), [&](const Rect& b) { return b.contains(mid); });
      if (in) covered += (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
    }
  }
  return std::max(0.0, free.area() - covered);
}

double rrt_star_gamma(double free_area) {
  // Karaman & Frazzoli (2011), Theorem 38: gamma > (2 (1 + 1/d))^(1/d) (mu(X_free) / zeta_d)^(1/d),
  // zeta_2 = pi (the unit disk's area), so gamma* = sqrt(3 mu / pi) in the plane.
  return 1.01 * std::sqrt(3.0 * std::max(0.0, free_area) / std::numbers::pi);
}

double rrt_star_radius(double gamma, std::size_t n, double cap) {
  const double nn = static_cast<double>(std::max<std::size_t>(n, 2));
  return std::min(cap, gamma * std::sqrt(std::log(nn) / nn));
}

RrtStar::RrtStar(const MotionValidator& validator, const LowLevelSettings& settings, RrtOptions options,
                 std::shared_ptr<const Guide> guide)
    : validator_(&validator),
      settings_(settings.resolved(validator.body().bounding_radius())),
      options_(options),
      guide_(std::move(guide)) {
  settings_.validate();
  if (!std::isfinite(options_.grid_cell) || options_.grid_cell < 0.0) {
    std::ostringstream msg;
    msg << "RrtStar: grid_cell must be finite and >= 0 (got " << options_.grid_cell << ")";
    throw std::invalid_argument(msg.str());
  }
  gamma_ = settings_.gamma > 0.0
               ? settings_.gamma
               : rrt_star_gamma(free_space_area(validator.world().map(), validator.body().bounding_radius()));
}

RrtResult RrtStar::plan(std::size_t eta_max, Rng& rng, const TerminationCondition& stop, double tube) const {
  if (eta_max < 2) {
    std::ostringstream msg;
    msg << "RrtStar::plan: eta_max must be at least 2 (got " << eta_max << ")";
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(tube) || tube <= 0.0) {
    std::ostringstream msg;
    msg << "RrtStar::plan: tube must be finite and > 0 (got " << tube << ")";
    throw std::invalid_argument(msg.str());
  }
  const rrt_detail::Sampler sampler(*validator_, settings_, guide_.get(), tube);
  if (settings_.waiting == Waiting::Allowed && validator_->has_constraints()) {
    rrt_detail::SiSearch search(*validator_, settings_, options_, gamma_, eta_max, rng, stop, sampler);
    return search.run();
  }
  rrt_detail::Search search(*validator_, settings_, options_, gamma_, eta_max, rng, stop, sampler);
  return search.run();
}

}  // namespace cecbs
