#include "constraint_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cecbs {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// floor((v - origin) / step) clamped to [0, n - 1]; monotone in v, so the
// cells of a box's corners bound the cells of every point inside it.
int clamped_index(double v, double origin, double step, int n) {
  const double k = std::floor((v - origin) / step);
  if (!(k > 0.0)) return 0;  // also -infinity
  if (k >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<int>(k);
}

}  // namespace

ConstraintGrid::ConstraintGrid(const std::vector<const ConstraintIndex*>& disks) : count_(disks.size()) {
  std::vector<std::vector<ConstraintIndex::SpanBox>> spans(disks.size());
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  double t_min = std::numeric_limits<double>::infinity();
  double t_max = -t_min;
  double side_sum = 0.0;
  double span_sum = 0.0;
  std::size_t finite_spans = 0;
  std::size_t boxes = 0;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    spans[i] = disks[i]->span_boxes();
    for (const ConstraintIndex::SpanBox& sb : spans[i]) {
      lo = lo.cwiseMin(sb.box.min);
      hi = hi.cwiseMax(sb.box.max);
      side_sum += (sb.box.max - sb.box.min).maxCoeff();
      ++boxes;
      for (double t : {sb.t_lo, sb.t_hi}) {
        if (!std::isfinite(t)) continue;
        t_min = std::min(t_min, t);
        t_max = std::max(t_max, t);
      }
      if (std::isfinite(sb.t_lo) && std::isfinite(sb.t_hi)) {
        span_sum += sb.t_hi - sb.t_lo;
        ++finite_spans;
      }
    }
  }
  if (boxes == 0) {
    first_.assign(2, 0);
    return;
  }
  // Cells about the size of a span box (a block of pieces): a short motion
  // then meets a few cells, and a span lands in a few.
  const double extent = std::max((hi - lo).maxCoeff(), 1e-9);
  cell_ = std::max(extent / kMaxCells, side_sum / static_cast<double>(boxes));
  origin_ = lo;
  nx_ = std::clamp(static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_)), 1, kMaxCells);
  ny_ = std::clamp(static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_)), 1, kMaxCells);
  if (t_max > t_min) {
    const double mean_span = finite_spans ? span_sum / static_cast<double>(finite_spans) : 0.0;
    slab_ = std::max((t_max - t_min) / kMaxCells, mean_span);
    t0_ = t_min;
    nt_ = std::clamp(static_cast<int>(std::ceil((t_max - t_min) / slab_)), 1, kMaxCells);
  }
  // Two passes over the spans (count, then fill) into one array; a disk is
  // listed once per cell (its spans come one after another).
  const std::size_t cells =
      static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) * static_cast<std::size_t>(nt_);
  std::vector<std::uint32_t> count(cells + 1, 0);
  std::vector<std::uint32_t> last(cells, kNone);
  const auto visit = [&](auto&& emit) {
    for (std::size_t i = 0; i < spans.size(); ++i) {
      const auto id = static_cast<std::uint32_t>(i);
      for (const ConstraintIndex::SpanBox& sb : spans[i]) {
        const Range r = range(sb.box.min, sb.box.max, sb.t_lo, sb.t_hi);
        for (int s = r.s0; s <= r.s1; ++s)
          for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x) {
              const std::size_t c = at(x, y, s);
              if (last[c] == id) continue;
              last[c] = id;
              emit(c, id);
            }
      }
    }
  };
  visit([&](std::size_t c, std::uint32_t) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  first_ = count;
  ids_.resize(first_.back());
  std::fill(last.begin(), last.end(), kNone);
  visit([&](std::size_t c, std::uint32_t id) { ids_[count[c]++] = id; });
}

int ConstraintGrid::cell_x(double x) const {
  return clamped_index(x, origin_.x(), cell_, nx_);
}
int ConstraintGrid::cell_y(double y) const {
  return clamped_index(y, origin_.y(), cell_, ny_);
}
int ConstraintGrid::slab(double t) const {
  return clamped_index(t, t0_, slab_, nt_);
}

ConstraintGrid::Range ConstraintGrid::range(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi) const {
  return {cell_x(lo.x()), cell_x(hi.x()), cell_y(lo.y()), cell_y(hi.y()), slab(t_lo), slab(t_hi)};
}

void ConstraintGrid::query(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi,
                           std::vector<std::uint32_t>& out) const {
  out.clear();
  if (ids_.empty()) return;
  const Range r = range(lo, hi, t_lo, t_hi);
  std::size_t cells_seen = 0;
  for (int s = r.s0; s <= r.s1; ++s)
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) {
        const std::size_t c = at(x, y, s);
        out.insert(out.end(), ids_.begin() + first_[c], ids_.begin() + first_[c + 1]);
        ++cells_seen;
      }
  if (cells_seen > 1) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
}

}  // namespace cecbs
