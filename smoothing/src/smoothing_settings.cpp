#include "cecbs/smoothing/smoothing_settings.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bspline_basis.hpp"

namespace cecbs {

namespace {
[[noreturn]] void bad(const std::string& field, const std::string& why) {
  throw std::invalid_argument("smoothing setting '" + field + "' " + why);
}
}  // namespace

void SmoothingSettings::validate() const {
  if (degree < 1 || degree > kMaxSplineDegree) {
    std::ostringstream got;
    got << "must be between 1 and " << kMaxSplineDegree << " (got " << degree << ")";
    bad("spline_degree", got.str());
  }
  if (fit != SplineFit::ControlPoints && fit != SplineFit::Smoothing) {
    bad("fit", "is not a known fit (got " + std::to_string(static_cast<int>(fit)) + ")");
  }
  if (knots != KnotPlacement::Uniform && knots != KnotPlacement::ChordLength) {
    bad("knots", "is not a known placement (got " + std::to_string(static_cast<int>(knots)) + ")");
  }
  if (samples_per_unit && (!std::isfinite(*samples_per_unit) || *samples_per_unit <= 0.0)) {
    std::ostringstream got;
    got << "must be finite and > 0 (got " << *samples_per_unit << ")";
    bad("samples_per_unit", got.str());
  }
  if (!s_schedule) return;
  if (s_schedule->empty()) bad("s_schedule", "must list at least one value");
  for (double s : *s_schedule) {
    if (!std::isfinite(s) || s < 0.0) {
      std::ostringstream got;
      got << "values must be finite and >= 0 (got " << s << ")";
      bad("s_schedule", got.str());
    }
  }
}

SmoothingSettings SmoothingSettings::resolved(double radius) const {
  if (!std::isfinite(radius) || radius <= 0.0) {
    std::ostringstream msg;
    msg << "SmoothingSettings::resolved: radius must be finite and > 0 (got " << radius << ")";
    throw std::invalid_argument(msg.str());
  }
  SmoothingSettings out = *this;
  if (!out.s_schedule) {
    out.s_schedule.emplace();
    for (const double k : kAutoScheduleRadii2) out.s_schedule->push_back(k * radius * radius);
  }
  if (!out.samples_per_unit) out.samples_per_unit = 1.0 / (kAutoSampleSpacingRadii * radius);
  return out;
}

}  // namespace cecbs
