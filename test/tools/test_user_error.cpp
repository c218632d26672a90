#include <catch2/catch.hpp>

#include <new>
#include <stdexcept>
#include <vector>

#include "cecbs/core/errors.hpp"
#include "cecbs/tools/user_error.hpp"

using namespace cecbs;
using namespace cecbs::tools;

TEST_CASE("user_error_message names the input and says what to do", "[user_error]") {
  const InputError input({"s.yaml", 3, 7}, "agents[0].radius", "radius must be > 0 (got 0)");
  CHECK(user_error_message(input, "s.yaml", "reading") ==
        "s.yaml:3:7: agents[0].radius: radius must be > 0 (got 0)");
  CHECK(user_error_message(std::bad_alloc(), "s.yaml", "solving") ==
        "s.yaml: out of memory while solving it: the input is too large for this machine (see Limits in "
        "README.md)");
  // What std::vector::reserve throws for a count beyond max_size().
  std::vector<double> v;
  try {
    v.reserve(v.max_size() + 1);
    FAIL("reserve accepted a count beyond max_size()");
  } catch (const std::length_error& e) {
    CHECK(
        user_error_message(e, "", "generating") ==
        "out of memory while generating: the input is too large for this machine (see Limits in README.md)");
  }
  CHECK(user_error_message(std::invalid_argument("-o: cannot write 'out': it is a directory"), "s.yaml",
                           "solving") == "-o: cannot write 'out': it is a directory");
}
