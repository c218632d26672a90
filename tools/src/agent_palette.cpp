// The colours and dash patterns that tell agents apart in the pictures, the
// animation and the video (svg_render.hpp).

#include <cmath>
#include <cstdio>
#include <string>

#include "cecbs/tools/svg_render.hpp"

namespace cecbs::tools {

namespace {

double hue_to_channel(double p, double q, double t) {
  t -= std::floor(t);
  if (t < 1.0 / 6.0) return p + (q - p) * 6.0 * t;
  if (t < 0.5) return q;
  if (t < 2.0 / 3.0) return p + (q - p) * (2.0 / 3.0 - t) * 6.0;
  return p;
}

}  // namespace

std::string agent_colour(std::size_t k) {
  // Hand-picked to differ in hue or lightness from each other, from the grey
  // obstacles and from the red of conflicts, and to read on white.
  static const char* const palette[] = {"#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22",
                                        "#393b79", "#843c39", "#637939", "#ce6dbd", "#8c6d31", "#5254a3",
                                        "#0868ac", "#41ab5d", "#e6ab02", "#7a0177", "#00a6a6", "#fdae6b",
                                        "#6baed6", "#b15928", "#9e9ac8", "#01665e", "#f768a1", "#4d9221"};
  constexpr std::size_t n = sizeof palette / sizeof palette[0];
  static_assert(n == kPaletteSize);
  if (k < n) return palette[k];
  // Golden-angle hues (137.5 degrees apart) never repeat and stay well spread;
  // HSL to RGB as in CSS Color 3, section 4.2.4.
  const double h = std::fmod(30.0 + 137.508 * static_cast<double>(k - n), 360.0) / 360.0;
  const double l = (k % 2 == 0) ? 0.38 : 0.50, s = 0.65;
  const double q = l < 0.5 ? l * (1.0 + s) : l + s - l * s, p = 2.0 * l - q;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(std::lround(255 * hue_to_channel(p, q, h + 1.0 / 3))),
                static_cast<int>(std::lround(255 * hue_to_channel(p, q, h))),
                static_cast<int>(std::lround(255 * hue_to_channel(p, q, h - 1.0 / 3))));
  return buf;
}

std::string agent_dash(std::size_t k) {
  static const char* const dashes[] = {"8 3", "2 3", "8 3 2 3"};
  return k < kPaletteSize ? std::string() : dashes[(k / kPaletteSize - 1) % 3];
}

}  // namespace cecbs::tools
