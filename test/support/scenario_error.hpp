#pragma once
// The error text parse_scenario gives for a scenario, for the tests that assert
// it (the reader's messages are part of its contract).

#include <catch2/catch.hpp>

#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/scenario_io.hpp"

namespace cecbs::test {

// The what() of the InputError that parsing `text` (as "s.yaml") throws.
inline std::string scenario_error(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("parse_scenario accepted:\n" << text);
  return "";
}

}  // namespace cecbs::test
