#pragma once
// Private to the commands: CLI11 checks that every command uses for the same
// kind of option, so that no option quietly accepts what it cannot mean.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>

namespace cecbs::tools {

// For an option that names a file to write: the empty path is refused
// ("--output: the path is empty"), since it would write nothing.
const CLI::Validator& output_path_check();

// For an option of an unsigned integer type of at most `max`: decimal digits
// only (no sign, no 0x, no exponent), at most `max`, so that "-1" is refused
// rather than wrapped around to 2^64 - 1 and "010" reads as ten (CLI11 on its
// own reads a leading 0 as octal). The value is passed on without leading
// zeros, so register it with ->transform() (->check() would drop the change).
CLI::Validator unsigned_check(std::uint64_t max);

template <typename Unsigned>
CLI::Validator unsigned_check() {
  static_assert(std::numeric_limits<Unsigned>::is_integer && !std::numeric_limits<Unsigned>::is_signed);
  return unsigned_check(std::numeric_limits<Unsigned>::max());
}

}  // namespace cecbs::tools
