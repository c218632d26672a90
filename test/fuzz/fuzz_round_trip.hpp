#pragma once
// The body of a reader's fuzz target whose format has a writer: the input is read with
// `parse(text, source)`; InputError is the documented answer to bad input, and any other
// exception, a crash, a leak or a hang is a finding. What reads must be written by
// `write` to text that reads again and writes the same text (README: files round-trip
// exactly); a difference aborts, and an exception there is not caught.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cecbs/core/errors.hpp"

namespace cecbs::fuzz {

template <class Parse, class Write>
int read_and_round_trip(const std::uint8_t* data, std::size_t size, Parse parse, Write write) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string written;
  try {
    written = write(parse(text, "fuzz.yaml"));
  } catch (const InputError&) {
    return 0;
  }
  if (write(parse(written, "written.yaml")) != written) std::abort();
  return 0;
}

}  // namespace cecbs::fuzz
