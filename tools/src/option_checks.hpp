#pragma once
// Private to the commands: CLI11 checks that every command uses for the same
// kind of option, so that no option quietly accepts what it cannot mean.

#include <CLI/CLI.hpp>

namespace cecbs::tools {

// For an option that names a file to write: the empty path is refused
// ("--output: the path is empty"), since it would write nothing.
const CLI::Validator& output_path_check();

}  // namespace cecbs::tools
