// The improvement curve chart (curve_svg.hpp) and `cecbs render --curve`.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "../support/cecbs_run.hpp"
#include "../support/scratch_files.hpp"
#include "cecbs/tools/curve_svg.hpp"

using namespace cecbs;
using namespace cecbs::tools;
using cecbs::test::cecbs_run;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("curve svg: one marker per improvement, the bound dashed, ticks on both axes", "[render][lns]") {
  Solution sol;
  sol.status = Status::Solved;
  sol.runtime_s = 10.0;
  sol.cost_curve = {{0.5, 1200.0}, {2.0, 1100.0}, {7.5, 1050.0}};
  sol.counters = {{"lower_bound", 1000.0}};
  const std::string svg = render_curve_svg(sol);
  CHECK(svg.rfind("<svg xmlns=", 0) == 0);
  CHECK(count(svg, "class=\"improvement\"") == 3);
  CHECK(count(svg, "class=\"lower-bound\"") == 1);
  CHECK_THAT(svg, Catch::Contains("stroke-dasharray"));
  CHECK_THAT(svg, Catch::Contains(">time [s]<"));
  CHECK_THAT(svg, Catch::Contains(">sum of costs<"));
  CHECK_THAT(svg, Catch::Contains(">10<"));    // an x tick at the runtime
  CHECK_THAT(svg, Catch::Contains(">1000<"));  // a y tick at the bound
  sol.counters.clear();
  CHECK(count(render_curve_svg(sol), "lower-bound") == 0);
}

TEST_CASE("curve svg: a solution without a curve is refused", "[render][lns][errors]") {
  Solution sol;
  sol.status = Status::Solved;
  CHECK_THROWS_WITH(render_curve_svg(sol), Catch::Contains("not solved with --anytime"));
}

TEST_CASE("cecbs render --curve draws an anytime solve and refuses a plain one", "[render][cli][lns]") {
  const std::filesystem::path dir = cecbs::test::scratch_dir("test_curve_svg", "cli");
  const std::string scenario = std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml";
  const std::string anytime = (dir / "anytime.yaml").string();
  const std::string plain = (dir / "plain.yaml").string();
  const std::string chart = (dir / "curve.svg").string();
  REQUIRE(cecbs_run("solve " + scenario + " --algorithm pp --anytime --lns-iterations 3 -q -o " + anytime)
              .status == 0);
  REQUIRE(cecbs_run("solve " + scenario + " --algorithm pp -q -o " + plain).status == 0);
  auto r = cecbs_run("render " + scenario + " " + anytime + " --curve " + chart);
  CHECK(r.status == 0);
  CHECK_THAT(cecbs::test::file_text(chart), Catch::Contains("class=\"lower-bound\""));
  r = cecbs_run("render " + scenario + " " + plain + " --curve " + chart);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("no cost curve"));
  r = cecbs_run("render " + scenario + " --curve " + chart);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--curve needs a SOLUTION"));
}
