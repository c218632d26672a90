#include "path_shortcut.hpp"

#include <algorithm>
#include <limits>

namespace cecbs {

std::vector<double> arc_lengths(const std::vector<Vec2>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) s[k] = s[k - 1] + (path[k] - path[k - 1]).norm();
  return s;
}

double path_length(const std::vector<Vec2>& path) {
  return path.empty() ? 0.0 : arc_lengths(path).back();
}

std::vector<Vec2> without_duplicates(const std::vector<Vec2>& path) {
  std::vector<Vec2> out;
  out.reserve(path.size());
  for (const Vec2& p : path)
    if (out.empty() || p != out.back()) out.push_back(p);
  // A path that starts and ends at one point keeps both ends.
  if (out.size() == 1 && path.size() > 1) out.push_back(path.back());
  return out;
}

double angle_at(const std::vector<Vec2>& path, std::size_t k) {
  if (k == 0 || k + 1 >= path.size()) return 180.0;
  return interior_angle_deg(path[k - 1], path[k], path[k + 1]);
}

double min_interior_angle(const std::vector<Vec2>& path) {
  double m = 180.0;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) m = std::min(m, angle_at(path, k));
  return m;
}

bool retimed_tail_valid(const MotionValidator& validator, const std::vector<Vec2>& path, std::size_t from,
                        double t_from, const std::optional<Vec2>& entered_from) {
  if (!validator.has_constraints()) return true;
  double t = t_from;
  for (std::size_t k = from; k + 1 < path.size(); ++k) {
    if (!validator.segment_constraint_free(path[k], path[k + 1], t)) return false;
    t += (path[k + 1] - path[k]).norm() / validator.speed();
  }
  if (!validator.has_heading()) return validator.arrival_valid(t);
  const bool last = from + 1 >= path.size();
  const double h = last && entered_from ? validator.edge_heading(*entered_from, path[from])
                                        : validator.final_heading(path);
  return validator.arrival_valid(t, h);
}

namespace {

// The path continues from a new point `from` (reached at t_from) into the old
// vertex path[next] and on: the piece from -> path[next] lies on an old segment
// (obstacle-free already), so only constraints are checked, with the new times.
bool rest_valid(const MotionValidator& validator, const Vec2& from, double t_from,
                const std::vector<Vec2>& path, std::size_t next) {
  if (!validator.has_constraints()) return true;
  if (!validator.segment_constraint_free(from, path[next], t_from)) return false;
  return retimed_tail_valid(validator, path, next, t_from + (path[next] - from).norm() / validator.speed(),
                            from);
}

// The angle rule of every change: a new angle is at least the minimum, or at
// least what the vertex had before (a violation may stay, never get worse).
bool angle_rule_ok(double new_deg, double old_deg, double min_angle_deg) {
  return new_deg >= min_angle_deg || new_deg >= old_deg;
}

// One forward pass of vertex elimination; returns true if a vertex went.
bool eliminate_pass(std::vector<Vec2>& path, const MotionValidator& validator, double min_angle_deg) {
  const double speed = validator.speed();
  std::vector<Vec2> out{path.front()};
  double t_back = 0.0;  // arrival time at out.back()
  bool removed = false;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const Vec2& a = out.back();
    const Vec2& c = path[k + 1];
    bool ok = true;
    if (out.size() >= 2) {
      const Vec2& before = out[out.size() - 2];
      ok = angle_rule_ok(interior_angle_deg(before, a, c), interior_angle_deg(before, a, path[k]),
                         min_angle_deg);
    }
    if (ok && k + 2 < path.size()) {
      ok = angle_rule_ok(interior_angle_deg(a, c, path[k + 2]), interior_angle_deg(path[k], c, path[k + 2]),
                         min_angle_deg);
    }
    ok = ok && validator.segment_valid(a, c, t_back) &&
         retimed_tail_valid(validator, path, k + 1, t_back + (c - a).norm() / speed, a);
    // The turns at a and c change when path[k] goes.
    ok = ok && (out.size() < 2 || validator.corner_clear(out[out.size() - 2], a, c)) &&
         (k + 2 >= path.size() || validator.corner_clear(a, c, path[k + 2]));
    if (ok) {
      removed = true;
    } else {
      t_back += (path[k] - a).norm() / speed;
      out.push_back(path[k]);
    }
  }
  out.push_back(path.back());
  path = std::move(out);
  return removed;
}

// Index of the segment [k, k+1] containing arc length u (s from arc_lengths).
std::size_t segment_of(const std::vector<double>& s, double u) {
  const auto it = std::upper_bound(s.begin(), s.end(), u);
  const std::size_t k = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
  return std::min(k, s.size() - 2);
}

Vec2 point_at(const std::vector<Vec2>& path, const std::vector<double>& s, std::size_t k, double u) {
  const double len = s[k + 1] - s[k];
  const double w = len > 0.0 ? (u - s[k]) / len : 0.0;
  return path[k] + w * (path[k + 1] - path[k]);
}

// Tries one shortcut between arc lengths u1 < u2; replaces `path` on success.
bool try_shortcut(std::vector<Vec2>& path, const MotionValidator& validator, double min_angle_deg, double u1,
                  double u2) {
  const std::vector<double> s = arc_lengths(path);
  const std::size_t i1 = segment_of(s, u1);
  const std::size_t i2 = segment_of(s, u2);
  if (i1 == i2) return false;  // on one segment: nothing to gain
  // Points (almost) on a vertex would make a zero-length segment; the
  // elimination pass handles vertex-to-vertex shortcuts.
  const double eps = 1e-9 * std::max(1.0, s.back());
  if (u1 - s[i1] < eps || s[i1 + 1] - u1 < eps || u2 - s[i2] < eps || s[i2 + 1] - u2 < eps) return false;
  const Vec2 p1 = point_at(path, s, i1, u1);
  const Vec2 p2 = point_at(path, s, i2, u2);
  const double chord = (p2 - p1).norm();
  if (!(chord < (u2 - u1) - eps)) return false;
  // The corners at path[i1] and path[i2 + 1] keep their legs' directions; only
  // the two new corners need the angle rule (they replace straight points).
  if (interior_angle_deg(path[i1], p1, p2) < min_angle_deg) return false;
  if (interior_angle_deg(p1, p2, path[i2 + 1]) < min_angle_deg) return false;
  const double t1 = u1 / validator.speed();
  if (!validator.segment_valid(p1, p2, t1)) return false;
  if (!validator.corner_clear(path[i1], p1, p2) || !validator.corner_clear(p1, p2, path[i2 + 1]))
    return false;
  if (!rest_valid(validator, p2, t1 + chord / validator.speed(), path, i2 + 1)) return false;
  std::vector<Vec2> out(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i1 + 1));
  out.push_back(p1);
  out.push_back(p2);
  out.insert(out.end(), path.begin() + static_cast<std::ptrdiff_t>(i2 + 1), path.end());
  path = std::move(out);
  return true;
}

// The chord of a cut of fraction f at vertex k is valid, and the rest with it.
bool cut_valid(const std::vector<Vec2>& path, std::size_t k, double f, double t_a,
               const MotionValidator& validator) {
  const Vec2& a = path[k - 1];
  const auto [p1, p2] = corner_cut(a, path[k], path[k + 1], f);
  const double t1 = t_a + (p1 - a).norm() / validator.speed();
  if (!validator.segment_valid(p1, p2, t1)) return false;
  if (!validator.corner_clear(a, p1, p2) || !validator.corner_clear(p1, p2, path[k + 1])) return false;
  return rest_valid(validator, p2, t1 + (p2 - p1).norm() / validator.speed(), path, k + 1);
}

// One pass of corner cutting; returns true if a vertex was cut.
bool cut_pass(std::vector<Vec2>& path, const MotionValidator& validator, double min_gain) {
  bool cut = false;
  double t_a = 0.0;  // arrival time at path[k - 1]
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const Vec2 a = path[k - 1];
    const double f = corner_cut_fraction(a, path[k], path[k + 1], min_gain,
                                         [&](double mid) { return cut_valid(path, k, mid, t_a, validator); });
    if (f > 0.0) {
      const auto [p1, p2] = corner_cut(a, path[k], path[k + 1], f);
      path[k] = p2;
      path.insert(path.begin() + static_cast<std::ptrdiff_t>(k), p1);
      cut = true;
      ++k;  // p2 is now path[k]; continue after it
      t_a += (p1 - a).norm() / validator.speed();
    }
    t_a += (path[k] - path[k - 1]).norm() / validator.speed();
  }
  return cut;
}

}  // namespace

std::vector<Vec2> eliminate_vertices(const std::vector<Vec2>& path, const MotionValidator& validator,
                                     double min_angle_deg, const TerminationCondition& stop) {
  std::vector<Vec2> out = without_duplicates(path);
  while (out.size() > 2 && !stop.should_stop() && eliminate_pass(out, validator, min_angle_deg)) {
  }
  return out;
}

std::vector<Vec2> random_shortcuts(const std::vector<Vec2>& path, const MotionValidator& validator,
                                   double min_angle_deg, std::size_t tries, Rng& rng,
                                   const TerminationCondition& stop) {
  std::vector<Vec2> out = without_duplicates(path);
  for (std::size_t i = 0; i < tries && out.size() > 2; ++i) {
    if (stop.should_stop()) break;
    const double total = path_length(out);
    double u1 = total * uniform01(rng);
    double u2 = total * uniform01(rng);
    if (u1 > u2) std::swap(u1, u2);
    try_shortcut(out, validator, min_angle_deg, u1, u2);
  }
  return out;
}

std::vector<Vec2> cut_corners(const std::vector<Vec2>& path, const MotionValidator& validator,
                              std::size_t passes, const TerminationCondition& stop) {
  std::vector<Vec2> out = without_duplicates(path);
  const double min_gain = 1e-9 * path_length(out);
  for (std::size_t p = 0; p < passes && out.size() > 2 && !stop.should_stop(); ++p)
    if (!cut_pass(out, validator, min_gain)) break;
  return out;
}

std::vector<Vec2> shortcut_path(const std::vector<Vec2>& path, const MotionValidator& validator,
                                const LowLevelSettings& settings, Rng& rng,
                                const TerminationCondition& stop) {
  const double alpha = settings.min_angle_deg;
  std::vector<Vec2> out = eliminate_vertices(path, validator, alpha, stop);
  out = random_shortcuts(out, validator, alpha, settings.shortcut_tries, rng, stop);
  out = eliminate_vertices(out, validator, alpha, stop);
  for (std::size_t p = 0; p < settings.corner_cut_passes && !stop.should_stop(); ++p) {
    const std::size_t before = out.size();
    const double len = path_length(out);
    out = eliminate_vertices(cut_corners(out, validator, 1, stop), validator, alpha, stop);
    if (out.size() == before && path_length(out) == len) break;
  }
  return out;
}

}  // namespace cecbs
