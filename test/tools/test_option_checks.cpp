#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "option_checks.hpp"

using namespace cecbs::tools;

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
