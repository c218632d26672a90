#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/cecbs_run.hpp"
#include "../support/scratch_files.hpp"
#include "cecbs/tools/batch_merge.hpp"

using namespace cecbs;
using namespace cecbs::tools;
namespace fs = std::filesystem;

namespace {
void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const std::string header = "scenario,seed,config,status,runtime_s,ratio\n";
}  // namespace

TEST_CASE("batch --merge: shards join into the batch's order, each run once", "[batch][merge]") {
  const fs::path dir = test::scratch_dir("batch_merge", "order");
  // Two shards of a batch of b.yaml and a.yaml, configurations pp and cbs, seeds 2 and 10;
  // shard 2 also holds a copy of one of shard 1's rows.
  write_text(dir / "s1.csv", header + "b.yaml,10,pp,solved,0.5,1.01\na.yaml,2,pp,solved,0.25,1.02\n" +
                                 "a.yaml,10,cbs,timeout,5,\n");
  write_text(dir / "s2.csv", header + "a.yaml,10,pp,solved,0.5,1.03\nb.yaml,2,cbs,solved,1,1.0\n" +
                                 "a.yaml,2,pp,solved,0.25,1.02\na.yaml,2,cbs,solved,2,1.0\n");
  const std::string out = (dir / "all.csv").string();
  CHECK(merge_batch_csvs({(dir / "s2.csv").string(), (dir / "s1.csv").string()}, out) == 6);
  // By scenario, then configuration by name, then seed by value (2 before 10).
  CHECK(test::file_text(out) == header +
                                    "a.yaml,2,cbs,solved,2,1.0\na.yaml,10,cbs,timeout,5,\n"
                                    "a.yaml,2,pp,solved,0.25,1.02\na.yaml,10,pp,solved,0.5,1.03\n"
                                    "b.yaml,2,cbs,solved,1,1.0\nb.yaml,10,pp,solved,0.5,1.01\n");
  // The CLI writes the same, and its summary reads it.
  const test::CommandRun r = test::cecbs_run("batch --merge " + (dir / "cli.csv").string() + " " +
                                             (dir / "s1.csv").string() + " " + (dir / "s2.csv").string());
  CHECK(r.status == 0);
  CHECK(r.err == "batch --merge: 6 rows of 2 CSVs into '" + (dir / "cli.csv").string() + "'\n");
  CHECK(test::file_text(dir / "cli.csv") == test::file_text(out));
  const test::CommandRun summary = test::cecbs_run("batch --summary " + out);
  CHECK(summary.status == 0);
  CHECK(summary.out.find("cbs     2/3") != std::string::npos);
  CHECK(summary.out.find("pp      3/3") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("batch --merge: the shards of a real batch merge into the whole batch's rows", "[batch][merge]") {
  const fs::path dir = test::scratch_dir("batch_merge", "real");
  const std::string scenes =
      std::string(CECBS_SOURCE_DIR) + "/data/room4x4_2.yaml " + CECBS_SOURCE_DIR + "/data/swap_gap.yaml";
  for (const std::string k : {"1", "2", "3"}) {
    const test::CommandRun r =
        test::cecbs_run("batch " + scenes + " --seeds 1..2 -q --algorithm pp -o " + (dir / "out").string() +
                        " --csv " + (dir / k).string() + ".csv --shard " + k + "/3");
    REQUIRE(r.status == 0);
  }
  const test::CommandRun merged =
      test::cecbs_run("batch --merge " + (dir / "all.csv").string() + " " + (dir / "3.csv").string() + " " +
                      (dir / "1.csv").string() + " " + (dir / "2.csv").string());
  REQUIRE(merged.status == 0);
  // A batch resumed into the merged CSV finds every run recorded.
  const test::CommandRun resumed =
      test::cecbs_run("batch " + scenes + " --seeds 1..2 -q --algorithm pp -o " + (dir / "out").string() +
                      " --csv " + (dir / "all.csv").string());
  CHECK(resumed.status == 0);
  CHECK(resumed.err.rfind("batch: 4 runs in this shard, 4 already in the CSV, 0 run now", 0) == 0);
  fs::remove_all(dir);
}

TEST_CASE("batch --merge: bad input is refused, naming it, and nothing is written",
          "[batch][merge][errors]") {
  const fs::path dir = test::scratch_dir("batch_merge", "errors");
  const std::string a = (dir / "a.csv").string(), b = (dir / "b.csv").string(),
                    out = (dir / "out.csv").string();
  auto merge = [&](const std::string& inputs) {
    return test::cecbs_run("batch --merge " + out + " " + inputs);
  };
  write_text(a, header + "x.yaml,1,pp,solved,0.5,1.01\n");

  write_text(b, header + "x.yaml,1,pp,solved,0.75,1.01\n");
  test::CommandRun r = merge(a + " " + b);
  CHECK(r.status == 2);
  CHECK(r.err == "error: batch --merge: two different rows of the run 'x.yaml' config pp seed 1: '" + a +
                     "' line 2 and '" + b + "' line 2; keep one of them, then merge\n");

  write_text(b, "scenario,seed,status,runtime_s,ratio\nx.yaml,2,solved,0.5,1.0\n");
  r = merge(a + " " + b);
  CHECK(r.status == 2);
  CHECK(r.err == "error: batch --merge: the CSV '" + b + "' has other columns than '" + a +
                     "' (header: scenario,seed,status,runtime_s,ratio; '" + a +
                     "': scenario,seed,config,status,runtime_s,ratio): merge only CSVs of one batch\n");

  write_text(b, header + "x.yaml,2,pp,solved,0.5\n");
  r = merge(a + " " + b);
  CHECK(r.err == "error: batch --merge: '" + b + "' line 2 has 5 fields, the header 6\n");

  write_text(b, header + "x.yaml,two,pp,solved,0.5,1\n");
  r = merge(a + " " + b);
  CHECK(r.err == "error: batch --merge: '" + b + "' line 2: seed 'two' is not a whole number\n");

  write_text(b, header + "x.yaml,2,pp,sol");
  r = merge(a + " " + b);
  CHECK(r.err ==
        "error: batch --merge: the last line of the CSV '" + b +
            "' has no newline (its batch was killed while writing it): resume that batch, which drops "
            "it, then merge\n");

  write_text(b, "");
  r = merge(a + " " + b);
  CHECK(r.err == "error: batch --merge: the CSV '" + b + "' is empty: it has no header\n");

  write_text(b, "name,value\nx,1\n");
  r = merge(b);
  CHECK(r.err == "error: batch --merge: the CSV '" + b + "' has no column scenario: it is no batch CSV\n");

  r = merge((dir / "none.csv").string());
  CHECK(r.err == "error: batch --merge: cannot read the CSV '" + (dir / "none.csv").string() + "'\n");

  r = test::cecbs_run("batch --merge " + a + " " + a);
  CHECK(r.status == 2);
  CHECK(r.err.find("is the same file as") != std::string::npos);
  CHECK(test::file_text(a) == header + "x.yaml,1,pp,solved,0.5,1.01\n");

  r = test::cecbs_run("batch --merge " + out);
  CHECK(r.status == 2);
  CHECK(r.err ==
        "error: batch --merge: give the CSVs to merge (INPUTS), e.g. batch --merge all.csv shard1.csv "
        "shard2.csv\n");
  CHECK(!fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("batch --merge and --summary refuse a run's options rather than ignore them", "[batch][merge]") {
  const auto err = [](const std::string& args) {
    const test::CommandRun r = test::cecbs_run("batch " + args);
    CHECK(r.status == 2);
    return r.err;
  };
  CHECK(err("--summary results.csv --seeds 1..3") ==
        "error: batch --summary: --seeds does not apply: --summary only reads CSVs and runs nothing\n");
  CHECK(err("--merge all.csv a.csv b.csv --time-limit 5") ==
        "error: batch --merge: --time-limit does not apply: --merge only reads CSVs and runs nothing\n");
  CHECK(err("--merge all.csv a.csv --config pp:'--algorithm pp'") ==
        "error: batch --merge: --config does not apply: --merge only reads CSVs and runs nothing\n");
  CHECK(err("--merge all.csv a.csv --markdown") ==
        "error: batch --merge: --markdown does not apply: --merge only reads CSVs and runs nothing\n");
}
