#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "../support/scratch_files.hpp"
#include "output_check.hpp"

using namespace cecbs::tools;
namespace fs = std::filesystem;

namespace {

fs::path scratch_dir(const std::string& name) {
  return cecbs::test::scratch_dir("test_output_check", name);
}

}  // namespace

TEST_CASE("an output that is an input is refused, by name, hard link or symbolic link", "[output_check]") {
  const fs::path dir = scratch_dir("same");
  const std::string scenario = (dir / "s.yaml").string();
  std::ofstream(scenario) << "map: {}\n";
  fs::create_hard_link(scenario, dir / "hard.yaml");
  fs::create_symlink("s.yaml", dir / "soft.yaml");
  const std::vector<NamedPath> inputs{{"the scenario", scenario}};
  CHECK_THROWS_WITH(check_outputs({{"-o", scenario}}, inputs),
                    "-o '" + scenario + "' is the same file as the scenario '" + scenario +
                        "': refusing to overwrite an input");
  for (const std::string other : {"hard.yaml", "soft.yaml", "./s.yaml", "../same/s.yaml"}) {
    const std::string out = (dir / other).string();
    INFO(out);
    CHECK_THROWS_WITH(check_outputs({{"--svg", out}}, inputs),
                      "--svg '" + out + "' is the same file as the scenario '" + scenario +
                          "': refusing to overwrite an input");
  }
  // Other files, streams and stdout are fine.
  check_outputs({{"-o", (dir / "plan.yaml").string()}, {"--svg", "/dev/null"}, {"--html", "-"}}, inputs);
  check_outputs({{"-o", "/dev/null"}}, {{"the scenario", "/dev/null"}});
}

TEST_CASE("two outputs that are one file are refused; a stream may be given twice", "[output_check]") {
  const fs::path dir = scratch_dir("twice");
  const std::string out = (dir / "p").string();
  CHECK_THROWS_WITH(check_outputs({{"--svg", out}, {"--html", (dir / "." / "p").string()}}, {}),
                    "--html '" + (dir / "." / "p").string() + "' and --svg '" + out +
                        "' are the same file: give each output its own");
  std::ofstream(out) << "x";
  fs::create_symlink("p", dir / "q");
  CHECK_THROWS_WITH(check_outputs({{"--svg", out}, {"--html", (dir / "q").string()}}, {}),
                    "--html '" + (dir / "q").string() + "' and --svg '" + out +
                        "' are the same file: give each output its own");
  check_outputs({{"--svg", "/dev/null"}, {"--html", "/dev/null"}}, {});
}

TEST_CASE("outputs that cannot be written are refused before anything runs, naming the option",
          "[output_check][errors]") {
  const fs::path dir = scratch_dir("unwritable");
  CHECK_THROWS_WITH(check_outputs({{"-o", ""}}, {}), "-o: cannot write '': the path is empty");
  CHECK_THROWS_WITH(check_outputs({{"--html", dir.string()}}, {}),
                    "--html: cannot write '" + dir.string() + "': it is a directory");
  const std::string missing = (dir / "missing" / "p.svg").string();
  CHECK_THROWS_WITH(check_outputs({{"--svg", missing}}, {}),
                    "--svg: cannot write '" + missing + "': its folder '" + (dir / "missing").string() +
                        "' does not exist");
  CHECK(fs::is_empty(dir));
}
