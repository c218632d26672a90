#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "option_checks.hpp"

using namespace cecbs::tools;

namespace {

// What a one-option app makes of `--n VALUE`: the value, or the error text.
template <typename T>
std::string parse(const std::string& value, const CLI::Validator& check) {
  CLI::App app;
  T n{};
  app.add_option("--n", n)->transform(check);
  try {
    std::vector<std::string> args{value, "--n"};  // last first, as CLI11 takes them
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return std::string("error: ") + e.what();
  }
  return std::to_string(n);
}

}  // namespace

TEST_CASE("unsigned options refuse signs, other bases and values past their type",
          "[option_checks][errors]") {
  const CLI::Validator u64 = unsigned_check<std::uint64_t>();
  CHECK(parse<std::uint64_t>("7", u64) == "7");
  CHECK(parse<std::uint64_t>("18446744073709551615", u64) == "18446744073709551615");
  CHECK(parse<std::uint64_t>("010", u64) == "10");  // CLI11 alone reads 8 (octal)
  CHECK(parse<std::uint64_t>("-1", u64) ==
        "error: --n: '-1' is not a whole number from 0 to 18446744073709551615");
  CHECK(parse<std::uint64_t>("18446744073709551616", u64) ==
        "error: --n: '18446744073709551616' is more than 18446744073709551615");
  CHECK(parse<std::uint64_t>("0x10", u64) ==
        "error: --n: '0x10' is not a whole number from 0 to 18446744073709551615");
  CHECK(parse<std::uint64_t>("+3", u64) ==
        "error: --n: '+3' is not a whole number from 0 to 18446744073709551615");
  CHECK(parse<std::uint64_t>("1e3", u64) ==
        "error: --n: '1e3' is not a whole number from 0 to 18446744073709551615");
  CHECK(parse<std::uint64_t>(" 5", u64) ==
        "error: --n: ' 5' is not a whole number from 0 to 18446744073709551615");
  CHECK(parse<std::uint64_t>("", u64) ==
        "error: --n: '' is not a whole number from 0 to 18446744073709551615");
  CHECK(parse<std::uint32_t>("4294967296", unsigned_check<std::uint32_t>()) ==
        "error: --n: '4294967296' is more than 4294967295");
}

TEST_CASE("an output option given the empty path is an error, not 'write nothing'",
          "[option_checks][errors]") {
  CLI::App app;
  std::string out = "unchanged";
  app.add_option("-o,--output", out)->check(output_path_check());
  std::vector<std::string> args{"", "-o"};  // last first, as CLI11 takes them
  CHECK_THROWS_WITH(app.parse(args), "--output: the path is empty");
  CHECK(out == "unchanged");
  args = {"plan.yaml", "-o"};
  app.parse(args);
  CHECK(out == "plan.yaml");
}
