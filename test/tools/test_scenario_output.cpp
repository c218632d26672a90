#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "../support/scratch_files.hpp"
#include "cecbs/core/input_limits.hpp"
#include "scenario_output.hpp"

using namespace cecbs::tools;
namespace fs = std::filesystem;

TEST_CASE("a scenario longer than the reader accepts is refused and nothing is written",
          "[scenario_output]") {
  const fs::path dir = cecbs::test::scratch_dir("test_scenario_output", "limit");
  const std::string path = (dir / "s.yaml").string();
  const std::string too_long(cecbs::limits::kMaxInputBytes + 1, '#');
  CHECK_THROWS_WITH(write_scenario_file(path, too_long),
                    "the scenario would be " + std::to_string(too_long.size()) + " bytes, more than the " +
                        std::to_string(cecbs::limits::kMaxInputBytes) +
                        " bytes a scenario file may have to be read back; use fewer obstacles or agents");
  CHECK_FALSE(fs::exists(path));
  // A text of the limit itself is written whole.
  const std::string at_limit(cecbs::limits::kMaxInputBytes, '#');
  write_scenario_file(path, at_limit);
  CHECK(fs::file_size(path) == at_limit.size());
}
