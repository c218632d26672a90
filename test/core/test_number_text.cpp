// Numbers as text (core/number_text.hpp): the shortest text reads back to the
// same double, bit for bit; each format's spelling of infinity and NaN; YAML
// floats keep a '.' before their exponent.
#include <catch2/catch.hpp>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <system_error>

#include "cecbs/core/number_text.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

double read_back(const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  REQUIRE(ec == std::errc());
  REQUIRE(end == text.data() + text.size());
  return v;
}

// Significant digits of a decimal text with a '.' or an exponent: the
// mantissa's digits from the first nonzero one.
int significant_digits(const std::string& text) {
  int n = 0;
  bool started = false;
  for (const char c : text) {
    if (c == 'e') break;
    if (c < '0' || c > '9') continue;
    started = started || c != '0';
    if (started) ++n;
  }
  return n;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

TEST_CASE("shortest_number reads back bit for bit, with no digit to spare", "[number_text]") {
  Rng rng(11);
  for (int i = 0; i < 20000; ++i) {
    // Random bit patterns cover every exponent; the non-finite ones are tested below.
    const double v = std::bit_cast<double>(static_cast<std::uint64_t>(rng()));
    if (!std::isfinite(v)) continue;
    const std::string text = shortest_number(v);
    INFO(text);
    CHECK(same_bits(read_back(text), v));
    // One significant digit fewer does not read back (an integer written out in
    // full, which is shorter than its exponent form, has more digits than it needs).
    const int digits = significant_digits(text);
    if (digits > 1 && text.find_first_of(".e") != std::string::npos) {
      char buf[64];
      const auto [end, ec] =
          std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, digits - 2);
      REQUIRE(ec == std::errc());
      CHECK_FALSE(same_bits(read_back(std::string(buf, end)), v));
    }
    CHECK(shortest_number(v, NonFinite::Yaml) == text);  // a format spells only inf and NaN
  }
  CHECK(shortest_number(0.1) == "0.1");
  CHECK(shortest_number(5.0) == "5");
  CHECK(shortest_number(-0.0) == "-0");
  CHECK(shortest_number(1e-05) == "1e-05");
  CHECK(shortest_number(std::numeric_limits<double>::max()) == "1.7976931348623157e+308");
}

TEST_CASE("each format spells infinity and NaN its own way, a NaN without sign", "[number_text]") {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(shortest_number(inf) == "inf");
  CHECK(shortest_number(-inf) == "-inf");
  CHECK(shortest_number(nan) == "nan");
  CHECK(shortest_number(-nan) == "nan");
  CHECK(shortest_number(inf, NonFinite::Yaml) == ".inf");
  CHECK(shortest_number(-inf, NonFinite::Yaml) == "-.inf");
  CHECK(shortest_number(nan, NonFinite::Yaml) == ".nan");
  CHECK(shortest_number(-nan, NonFinite::Yaml) == ".nan");
}

TEST_CASE("format_number keeps a '.' before an exponent, so YAML 1.1 reads a float", "[number_text]") {
  CHECK(format_number(1e-05) == "1.0e-05");
  CHECK(format_number(2.5e-07) == "2.5e-07");
  CHECK(format_number(1e+300) == "1.0e+300");
  CHECK(format_number(5.0) == "5");
  CHECK(format_number(0.25) == "0.25");
  CHECK(format_number(std::numeric_limits<double>::infinity()) == ".inf");
  CHECK(same_bits(read_back(format_number(1e-05)), 1e-05));
  CHECK(format_point({1.5, -2.0}) == "[1.5, -2]");
  CHECK(format_rect(Rect{{0, 0}, {1e-05, 3}}) == "[[0, 0], [1.0e-05, 3]]");
}
