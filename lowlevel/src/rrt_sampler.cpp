#include "rrt_sampler.hpp"

#include <cmath>
#include <numbers>

#include "rrt_star.hpp"

namespace cecbs::rrt_detail {

Rect sample_region(const MotionValidator& validator) {
  const Rect& bounds = validator.world().map().bounds;
  const Body& body = validator.body();
  const double r = validator.has_heading() ? body.inscribed_radius() : body.bounding_radius();
  return {bounds.min + Vec2(r, r), bounds.max - Vec2(r, r)};
}

Sampler::Sampler(const MotionValidator& validator, const LowLevelSettings& settings, const Guide* guide,
                 double tube)
    : region_(sample_region(validator)),
      goal_(validator.agent().goal),
      goal_bias_(settings.goal_bias),
      guide_bias_(guide && guide->points.size() >= 2 ? settings.guide_bias : 0.0),
      guide_(guide),
      half_width_(kTubeRadii * (validator.body().bounding_radius() + validator.margin()) * tube) {}

Vec2 Sampler::operator()(Rng& rng) const {
  const double u = uniform01(rng);
  if (u < goal_bias_) return goal_;
  if (u < goal_bias_ + guide_bias_) {
    const Vec2 c = guide_->at(uniform(rng, 0.0, guide_->length()));
    const double angle = uniform(rng, 0.0, 2.0 * std::numbers::pi);
    const double r = half_width_ * std::sqrt(uniform01(rng));
    const Vec2 p = c + r * Vec2(std::cos(angle), std::sin(angle));
    return p.cwiseMax(region_.min).cwiseMin(region_.max);
  }
  const double x = uniform(rng, region_.min.x(), region_.max.x());
  const double y = uniform(rng, region_.min.y(), region_.max.y());
  return {x, y};
}

const char* unplannable(const MotionValidator& validator, const Rect& region) {
  if (!(region.min.x() <= region.max.x() && region.min.y() <= region.max.y()))
    return "the bounds are too small for the body";
  if (!validator.point_clear(validator.agent().start) || !validator.point_clear(validator.agent().goal))
    return "start or goal is not clear of obstacles and bounds";
  return nullptr;
}

Vec2 steer_towards(const Vec2& from, const Vec2& to, double step) {
  const double d = (to - from).norm();
  if (d <= step) return to;
  return from + (to - from) * (step / d);
}

}  // namespace cecbs::rrt_detail
