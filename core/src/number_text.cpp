#include "cecbs/core/number_text.hpp"

#include <charconv>
#include <cmath>

namespace cecbs {

std::string shortest_number(double value, NonFinite spelling) {
  const bool yaml = spelling == NonFinite::Yaml;
  if (std::isnan(value)) return yaml ? ".nan" : "nan";
  if (std::isinf(value)) return value > 0 ? (yaml ? ".inf" : "inf") : (yaml ? "-.inf" : "-inf");
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

std::string format_number(double value) {
  std::string text = shortest_number(value, NonFinite::Yaml);
  const std::size_t e = text.find('e');
  if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
  return text;
}

std::string format_point(const Vec2& p) {
  // Appended piece by piece: GCC 12 gives a false -Wrestrict on "[" + std::string&&.
  std::string out = "[";
  out += format_number(p.x());
  out += ", ";
  out += format_number(p.y());
  return out += "]";
}

std::string format_rect(const Rect& r) {
  // Appended piece by piece: GCC 12 gives a false -Wrestrict on "[" + std::string&&.
  std::string out = "[";
  out += format_point(r.min);
  out += ", ";
  out += format_point(r.max);
  return out += "]";
}

}  // namespace cecbs
