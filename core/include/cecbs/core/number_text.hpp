#pragma once
// Numbers as text: the one place that turns a double into its shortest exact
// decimal form, and that chooses how each written format spells infinity and NaN.
//
// Every writer of exact numbers goes through shortest_number: the scenario and
// solution YAML, the recorded planner settings, `cecbs bound` and `import`, the
// picture's JSON, the video's ffmpeg arguments, the Python bindings and the
// messages that quote a number. The finite text is the same everywhere; only the
// spelling of inf and NaN (and, for YAML floats, ".0" before an exponent) belongs
// to the format, and the caller chooses it here by name. (Rounded figures, such as
// the batch CSV's 12 digits or the pictures' fixed decimals, are not exact numbers
// and are not written here.)

#include <string>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

// How a non-finite value is written: C's "inf", "-inf", "nan" (CSV, messages)
// or YAML's ".inf", "-.inf", ".nan" (files cecbs reads back). A NaN's sign is never written.
enum class NonFinite { Plain, Yaml };

// The shortest decimal text that reads back to exactly `value` (std::to_chars
// without a precision, the round-trip guarantee of [charconv.to.chars]: at most
// 17 significant digits, e.g. "0.1", "5", "1e-05"); non-finite values as `spelling` says.
std::string shortest_number(double value, NonFinite spelling = NonFinite::Plain);

// A YAML float scalar: shortest_number(value, NonFinite::Yaml) with ".0" before an
// exponent that has no '.' ("1.0e-05"), because YAML 1.1 readers (PyYAML) read
// "1e-05" as a string. Integral values stay as they are ("5").
std::string format_number(double value);
// "[x, y]" with format_number.
std::string format_point(const Vec2& p);
// "[[min.x, min.y], [max.x, max.y]]" with format_point.
std::string format_rect(const Rect& r);

}  // namespace cecbs
