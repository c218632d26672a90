// `cecbs render` run as the program runs it, for what it refuses to write.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "../support/cecbs_run.hpp"
#include "../support/scratch_files.hpp"

using cecbs::test::cecbs_run;
namespace fs = std::filesystem;

namespace {

fs::path scratch_dir(const std::string& name) {
  return cecbs::test::scratch_dir("test_render_command", name);
}

}  // namespace

TEST_CASE("cecbs render refuses to draw over its scenario or its solution", "[render][cli][errors]") {
  const fs::path dir = scratch_dir("self");
  const std::string scenario = (dir / "s.yaml").string();
  fs::copy_file(std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml", scenario);
  const std::string original = cecbs::test::file_text(scenario);
  auto r = cecbs_run("render " + scenario + " -o " + scenario);
  CHECK(r.status == 2);
  CHECK(r.err == "error: render: -o '" + scenario + "' is the same file as the scenario '" + scenario +
                     "': refusing to overwrite an input\n");
  const std::string solution = (dir / "sol.yaml").string();
  REQUIRE(cecbs_run("solve " + scenario + " -q -o " + solution).status == 0);
  const std::string plan = cecbs::test::file_text(solution);
  fs::create_symlink("sol.yaml", dir / "link.yaml");
  r = cecbs_run("render " + scenario + " " + solution + " --html " + (dir / "link.yaml").string());
  CHECK(r.status == 2);
  CHECK(r.err == "error: render: --html '" + (dir / "link.yaml").string() +
                     "' is the same file as the solution '" + solution +
                     "': refusing to overwrite an input\n");
  CHECK(cecbs::test::file_text(scenario) == original);
  CHECK(cecbs::test::file_text(solution) == plan);
}

TEST_CASE("cecbs render: empty paths and folders are refused, devices are written", "[render][cli][errors]") {
  const fs::path dir = scratch_dir("outputs");
  const std::string scenario = std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml";
  auto r = cecbs_run("render " + scenario + " -o ''");
  CHECK(r.status == 2);
  CHECK(r.err == "--output: the path is empty");
  r = cecbs_run("render " + scenario + " -o " + dir.string());
  CHECK(r.status == 2);
  CHECK(r.err == "error: render: -o: cannot write '" + dir.string() + "': it is a directory\n");
  r = cecbs_run("render " + scenario + " -q -o /dev/null");
  CHECK(r.status == 0);
  CHECK(fs::is_character_file("/dev/null"));
  CHECK(fs::is_empty(dir));
}

TEST_CASE("cecbs render --title '' --no-status: a picture with no title and no status line",
          "[render][cli]") {
  const fs::path dir = scratch_dir("bare");
  const std::string scenario = std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml";
  const std::string with = (dir / "with.svg").string(), bare = (dir / "bare.svg").string();
  REQUIRE(cecbs_run("render " + scenario + " -q -o " + with).status == 0);
  CHECK(cecbs::test::file_text(with).find("<title>swap_gap.yaml") != std::string::npos);
  REQUIRE(cecbs_run("render " + scenario + " -q --title '' --no-status --instants 0 -o " + bare).status == 0);
  const std::string text = cecbs::test::file_text(bare);
  CHECK(text.find("<title>") == std::string::npos);
  CHECK(text.find("class=\"title\"") == std::string::npos);
  CHECK(text.find("class=\"status\"") == std::string::npos);
  auto r = cecbs_run("render " + scenario + " -q --instants 51 -o " + bare);
  CHECK(r.status == 2);
  CHECK(r.err.find("--instants") != std::string::npos);
}

TEST_CASE("cecbs render refuses a plan for another scenario, as validate would, naming the mismatch",
          "[render][cli][errors]") {
  const fs::path dir = scratch_dir("foreign");
  const std::string data = std::string(CECBS_SOURCE_DIR) + "/data/";
  const std::string solution = (dir / "star3.yaml").string();
  REQUIRE(cecbs_run("solve " + data + "star3.yaml --seed 1 -q -o " + solution).status == 0);
  // room4x4_4's agents share star3's names (a0, a1, a2) and are elsewhere.
  const std::string other = data + "room4x4_4.yaml";
  const std::string svg = (dir / "p.svg").string(), html = (dir / "p.html").string();
  auto r = cecbs_run("render " + other + " " + solution + " -o " + svg + " --html " + html);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::StartsWith("error: render: '" + solution + "' is not a plan for '" + other +
                                      "': agent 'a0' starts at (270, 490), not at its start ("));
  CHECK_THAT(r.err, Catch::EndsWith("(cecbs validate " + other + " " + solution + " lists every problem)\n"));
  CHECK_FALSE(fs::exists(svg));
  CHECK_FALSE(fs::exists(html));
  // Its own scenario draws it.
  CHECK(cecbs_run("render " + data + "star3.yaml " + solution + " -q -o " + svg).status == 0);
}

TEST_CASE("cecbs render -o - prints the SVG; the marks' options reach the picture", "[render][cli]") {
  const std::string data = std::string(CECBS_SOURCE_DIR) + "/data/";
  auto r = cecbs_run("render " + data + "swap_gap.yaml -o -");
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg", 0) == 0);
  CHECK(r.out.find("wrote") == std::string::npos);
  CHECK(r.out.find("class=\"label\"") != std::string::npos);
  CHECK(r.out.find("class=\"axes\"") == std::string::npos);
  r = cecbs_run("render " + data +
                "swap_gap.yaml --axes --no-names --no-markers --no-legend --no-scale-bar -o -");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("class=\"axes\"") != std::string::npos);
  for (const char* gone :
       {"class=\"label\"", "class=\"start-marker\"", "class=\"legend-text\"", "class=\"scale-bar\""})
    CHECK(r.out.find(gone) == std::string::npos);
  r = cecbs_run("render " + data + "swap_gap.yaml " + data + "swap_gap.yaml --html -");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--html: '-' (stdout) is taken only by -o, for the SVG"));
}

TEST_CASE("cecbs render: an output named for another format is refused, not written in the wrong one",
          "[render][cli][errors]") {
  const fs::path dir = scratch_dir("extensions");
  const std::string scenario = std::string(CECBS_SOURCE_DIR) + "/data/pillars.yaml";
  auto r = cecbs_run("render " + scenario + " -o " + (dir / "plan.png").string());
  CHECK(r.status == 2);
  CHECK(r.err == "error: render: -o " + (dir / "plan.png").string() +
                     ": -o writes an SVG picture (FILE.svg); an animated page is --html FILE.html, a video "
                     "--video FILE.mp4 or .gif\n");
  CHECK_FALSE(fs::exists(dir / "plan.png"));
  const std::string solution = (dir / "sol.yaml").string();
  REQUIRE(cecbs_run("solve " + scenario + " -q -o " + solution).status == 0);
  r = cecbs_run("render " + scenario + " " + solution + " --html " + (dir / "page.svg").string());
  CHECK(r.status == 2);
  CHECK(r.err.find("--html writes an HTML page (FILE.html)") != std::string::npos);
  CHECK(cecbs_run("render " + scenario + " " + solution + " -q -o " + (dir / "plan.SVG").string() +
                  " --html " + (dir / "page.html").string())
            .status == 0);
  CHECK(fs::exists(dir / "plan.SVG"));
  CHECK(fs::exists(dir / "page.html"));
}
