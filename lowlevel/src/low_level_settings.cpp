#include "cecbs/lowlevel/low_level_settings.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cecbs {

namespace {
template <typename T>
[[noreturn]] void bad(const std::string& field, const std::string& rule, T got) {
  std::ostringstream msg;
  msg << "low-level setting '" << field << "' " << rule << " (got " << got << ")";
  throw std::invalid_argument(msg.str());
}
bool finite_positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
}  // namespace

void LowLevelSettings::validate() const {
  if (eta_max < 2) bad("eta_max", "must be at least 2", eta_max);
  if (eta_min < 2) bad("eta_min", "must be at least 2", eta_min);
  if (eta_min > eta_max) bad("eta_min", "must not exceed eta_max = " + std::to_string(eta_max), eta_min);
  if (!(eta_step > 0.0 && eta_step < 1.0)) bad("eta_step", "must be in (0, 1)", eta_step);
  if (eta_cap != 0 && eta_cap < eta_max)
    bad("eta_cap", "must be 0 (16 x eta_max) or at least eta_max = " + std::to_string(eta_max), eta_cap);
  if (step && !finite_positive(*step)) bad("step", "must be finite and > 0", *step);
  if (!(goal_bias >= 0.0 && goal_bias < 1.0)) bad("goal_bias", "must be in [0, 1)", goal_bias);
  if (!(guide_bias >= 0.0 && guide_bias < 1.0 && goal_bias + guide_bias < 1.0))
    bad("guide_bias", "must be in [0, 1) with goal_bias + guide_bias < 1", guide_bias);
  if (!std::isfinite(gamma) || gamma < 0.0) bad("gamma", "must be finite and >= 0 (0 = automatic)", gamma);
  if (radius_cap && !finite_positive(*radius_cap)) bad("radius_cap", "must be finite and > 0", *radius_cap);
  if (!(min_angle_deg >= 0.0 && min_angle_deg < 180.0))
    bad("min_angle", "must be in [0, 180)", min_angle_deg);
  if (safety_margin && (!std::isfinite(*safety_margin) || *safety_margin < 0.0))
    bad("safety_margin", "must be finite and >= 0", *safety_margin);
  if (smoothing_clearance && (!std::isfinite(*smoothing_clearance) || *smoothing_clearance < 0.0))
    bad("smoothing_clearance", "must be finite and >= 0", *smoothing_clearance);
}

LowLevelSettings LowLevelSettings::resolved(double radius) const {
  if (!finite_positive(radius)) {
    std::ostringstream msg;
    msg << "LowLevelSettings::resolved: radius must be finite and > 0 (got " << radius << ")";
    throw std::invalid_argument(msg.str());
  }
  LowLevelSettings out = *this;
  out.step = step.value_or(kAutoStepRadii * radius);
  out.radius_cap = radius_cap.value_or(kAutoRadiusCapRadii * radius);
  out.safety_margin = safety_margin.value_or(kAutoSafetyMarginRadii * radius);
  out.smoothing_clearance = smoothing_clearance.value_or(kAutoSmoothingClearanceRadii * radius);
  return out;
}

namespace {
double set_length(const std::optional<double>& v, const char* name) {
  if (!v) throw std::logic_error(std::string("low-level setting '") + name + "' is auto: resolve it first");
  return *v;
}
}  // namespace

double LowLevelSettings::step_length() const {
  return set_length(step, "step");
}
double LowLevelSettings::neighbour_cap() const {
  return set_length(radius_cap, "radius_cap");
}
double LowLevelSettings::margin() const {
  return set_length(safety_margin, "safety_margin");
}
double LowLevelSettings::clearance() const {
  return set_length(smoothing_clearance, "smoothing_clearance");
}

}  // namespace cecbs
