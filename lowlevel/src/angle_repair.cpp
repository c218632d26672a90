#include "angle_repair.hpp"

#include <sstream>
#include <stdexcept>

#include "path_shortcut.hpp"

namespace cecbs {

bool satisfies_min_angle(const std::vector<Vec2>& path, double min_angle_deg) {
  for (std::size_t k = 1; k + 1 < path.size(); ++k)
    if (angle_at(path, k) < min_angle_deg) return false;
  return true;
}

Vec2 moved_vertex(const Vec2& a, const Vec2& b, const Vec2& c, double lambda) {
  const Vec2 ac = c - a;
  const double len2 = ac.squaredNorm();
  Vec2 target = 0.5 * (a + c);
  if (len2 > 0.0) {
    const double u = (b - a).dot(ac) / len2;
    if (u > 0.0 && u < 1.0) target = a + u * ac;  // foot of the perpendicular, inside [a, c]
  }
  return b + lambda * (target - b);
}

namespace {

constexpr int kBisectionSteps = 48;  // 2^-48 of the move: far below any length scale here

double time_at_vertex(const std::vector<Vec2>& path, std::size_t k, double speed) {
  double s = 0.0;
  for (std::size_t i = 1; i <= k; ++i) s += (path[i] - path[i - 1]).norm();
  return s / speed;
}

// Rule (1): drop vertex k when its neighbours see each other.
bool try_remove(std::vector<Vec2>& path, std::size_t k, const MotionValidator& validator,
                const PathCheck& accept) {
  const Vec2& a = path[k - 1];
  const Vec2& c = path[k + 1];
  const double t_a = time_at_vertex(path, k - 1, validator.speed());
  if (!validator.segment_valid(a, c, t_a)) return false;
  if (!retimed_tail_valid(validator, path, k + 1, t_a + (c - a).norm() / validator.speed(), a)) return false;
  // The turns at a and c change when vertex k goes.
  if (k >= 2 && !validator.corner_clear(path[k - 2], a, c)) return false;
  if (k + 2 < path.size() && !validator.corner_clear(a, c, path[k + 2])) return false;
  if (accept) {
    std::vector<Vec2> changed = path;
    changed.erase(changed.begin() + static_cast<std::ptrdiff_t>(k));
    if (!accept(changed)) return false;
  }
  path.erase(path.begin() + static_cast<std::ptrdiff_t>(k));
  return true;
}

// The smallest move fraction (to bisection precision) at which the angle at the
// moved vertex reaches `min_angle_deg`; the invariant keeps angle(hi) >= min.
double needed_fraction(const Vec2& a, const Vec2& b, const Vec2& c, double min_angle_deg) {
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (interior_angle_deg(a, moved_vertex(a, b, c, mid), c) >= min_angle_deg)
      hi = mid;
    else
      lo = mid;
  }
  return hi;
}

// Rule (2): move vertex k towards the line through its neighbours.
bool try_move(std::vector<Vec2>& path, std::size_t k, double min_angle_deg, const MotionValidator& validator,
              const PathCheck& accept) {
  const Vec2 a = path[k - 1];
  const Vec2 b = path[k];
  const Vec2 c = path[k + 1];
  const double speed = validator.speed();
  const double t_a = time_at_vertex(path, k - 1, speed);
  const double need = needed_fraction(a, b, c, min_angle_deg);
  // The needed move first (it disturbs the neighbours least), then further
  // towards the line; the full move equals rule (1), which already failed.
  for (const double w : {0.0, 0.25, 0.5, 0.75}) {
    const double lambda = need + w * (1.0 - need);
    const Vec2 p = moved_vertex(a, b, c, lambda);
    if (interior_angle_deg(a, p, c) < min_angle_deg) continue;
    const double t_p = t_a + (p - a).norm() / speed;
    if (!validator.segment_valid(a, p, t_a) || !validator.segment_valid(p, c, t_p)) continue;
    if (!retimed_tail_valid(validator, path, k + 1, t_p + (c - p).norm() / speed, p)) continue;
    // The turns at a, p and c change with the move.
    if ((k >= 2 && !validator.corner_clear(path[k - 2], a, p)) || !validator.corner_clear(a, p, c) ||
        (k + 2 < path.size() && !validator.corner_clear(p, c, path[k + 2])))
      continue;
    if (accept) {
      std::vector<Vec2> changed = path;
      changed[k] = p;
      if (!accept(changed)) continue;
    }
    path[k] = p;
    return true;
  }
  return false;
}

std::optional<std::size_t> first_violation(const std::vector<Vec2>& path, double min_angle_deg) {
  for (std::size_t k = 1; k + 1 < path.size(); ++k)
    if (angle_at(path, k) < min_angle_deg) return k;
  return std::nullopt;
}

}  // namespace

AngleRepairResult repair_angles(const std::vector<Vec2>& path, double min_angle_deg,
                                const MotionValidator& validator, const TerminationCondition& stop,
                                const PathCheck& accept) {
  if (!(min_angle_deg >= 0.0 && min_angle_deg < 180.0)) {
    std::ostringstream msg;
    msg << "repair_angles: min_angle_deg must be in [0, 180) (got " << min_angle_deg << ")";
    throw std::invalid_argument(msg.str());
  }
  AngleRepairResult res;
  res.path = without_duplicates(path);
  const std::size_t budget = 8 * res.path.size() + 32;
  for (std::size_t changes = 0;; ++changes) {
    const std::optional<std::size_t> k = first_violation(res.path, min_angle_deg);
    if (!k) {
      res.ok = true;
      return res;
    }
    if (changes >= budget || stop.should_stop()) {
      res.failed_vertex = k;
      return res;
    }
    if (try_remove(res.path, *k, validator, accept)) {
      ++res.removed;
    } else if (try_move(res.path, *k, min_angle_deg, validator, accept)) {
      ++res.moved;
    } else {
      res.failed_vertex = k;
      return res;
    }
  }
}

}  // namespace cecbs
