#include <catch2/catch.hpp>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "../support/cecbs_run.hpp"
#include "../support/scratch_files.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/tools/batch.hpp"

#include "csv.hpp"

extern char** environ;

using namespace cecbs;
using namespace cecbs::tools;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("cecbs_test_batch_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::vector<std::string>> read_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(parse_csv_line(line));
  return rows;
}

// The index of the named CSV column.
std::size_t column(const std::string& name) {
  const auto& cols = batch_csv_columns();
  return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
}

// Rows without the columns that depend on the machine's speed (runtime, file name order).
std::multiset<std::string> stable_rows(const fs::path& csv) {
  std::multiset<std::string> out;
  const auto rows = read_rows(csv);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::vector<std::string> r = rows[k];
    r[column("runtime_s")] = "";
    out.insert(csv_line(r));
  }
  return out;
}

// A path as batch names solution files after it: '/' and ' ' become '_', with no '_' in front.
std::string encoded(const fs::path& path) {
  std::string out = path.lexically_normal().string();
  for (char& c : out)
    if (c == '/' || c == ' ') c = '_';
  return out.substr(out.find_first_not_of('_'));
}

// Every file of a folder, by name, with its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    out[entry.path().filename().string()] =
        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return out;
}

BatchSpec small_batch(const fs::path& out, int jobs) {
  BatchSpec spec;
  spec.inputs = {std::string(CECBS_SOURCE_DIR) + "/data/room4x4_2.yaml",
                 std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml"};
  spec.seeds = parse_seeds("1..3");
  spec.out_dir = out.string();
  spec.jobs = jobs;
  spec.progress = false;
  spec.overrides.set("time_limit", "60");
  return spec;
}
}  // namespace

TEST_CASE("seed lists and shards parse, bad ones are named", "[batch]") {
  CHECK(parse_seeds("1..3,7") == std::vector<std::uint64_t>{1, 2, 3, 7});
  CHECK(parse_seeds("5") == std::vector<std::uint64_t>{5});
  CHECK_THROWS_WITH(parse_seeds("1..x"), Catch::Contains("'x' is not a non-negative integer"));
  CHECK_THROWS_WITH(parse_seeds("5..2"), Catch::Contains("range 5..2 is empty"));
  CHECK_THROWS_WITH(parse_seeds("-1"), "bad seed list '-1': '-1' is not a non-negative integer");
  CHECK_THROWS_WITH(parse_seeds("1,18446744073709551616"),
                    "bad seed list '1,18446744073709551616': '18446744073709551616' is more than "
                    "18446744073709551615");
  CHECK(parse_shard("2/4") == std::pair<int, int>{2, 4});
  CHECK_THROWS_WITH(parse_shard("5/4"), Catch::Contains("expected K/N with 1 <= K <= N"));
  CHECK_THROWS_WITH(expand_inputs({"/nonexistent/*.yaml"}), Catch::Contains("matches nothing"));
}

TEST_CASE("batch: --jobs 2 and --jobs 1 give the same rows - a second run adds nothing", "[batch]") {
  const fs::path d1 = fresh_dir("j1");
  const fs::path d2 = fresh_dir("j2");
  const BatchSummary s1 = run_batch(small_batch(d1, 1), TerminationCondition());
  const BatchSummary s2 = run_batch(small_batch(d2, 2), TerminationCondition());
  CHECK(s1.total == 6);
  CHECK(s1.run == 6);
  CHECK(s2.run == 6);
  CHECK(s1.solved == 6);
  CHECK(stable_rows(d1 / "results.csv") == stable_rows(d2 / "results.csv"));
  const BatchSummary again = run_batch(small_batch(d1, 2), TerminationCondition());
  CHECK(again.skipped == 6);
  CHECK(again.run == 0);
  CHECK(read_rows(d1 / "results.csv").size() == 7);  // header + 6
  fs::remove_all(d1);
  fs::remove_all(d2);
}

TEST_CASE("batch: shards are disjoint and together cover the batch", "[batch]") {
  const fs::path d = fresh_dir("shards");
  std::multiset<std::string> keys;
  for (int k = 1; k <= 3; ++k) {
    BatchSpec spec = small_batch(d, 1);
    spec.shard_index = k;
    spec.shard_count = 3;
    spec.csv = (d / ("shard" + std::to_string(k) + ".csv")).string();
    CHECK(run_batch(spec, TerminationCondition()).total == 2);
    const auto rows = read_rows(spec.csv);
    for (std::size_t r = 1; r < rows.size(); ++r) keys.insert(rows[r][0] + "#" + rows[r][1]);
  }
  CHECK(keys.size() == 6);
  CHECK(std::set<std::string>(keys.begin(), keys.end()).size() == 6);
  fs::remove_all(d);
}

TEST_CASE("batch: a killed batch resumes without duplicate or missing rows", "[batch]") {
  const fs::path d = fresh_dir("kill");
  const std::string exe = std::string(CECBS_BINARY_DIR) + "/bin/cecbs";
  const std::string csv = (d / "results.csv").string();
  std::vector<std::string> args{exe,
                                "batch",
                                std::string(CECBS_SOURCE_DIR) + "/data/room4x4_2.yaml",
                                std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml",
                                "--seeds",
                                "1..4",
                                "--jobs",
                                "1",
                                "-o",
                                d.string(),
                                "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  REQUIRE(::posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) == 0);
  // Kill it as soon as the first row is in (or when it is done).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(csv) && read_rows(csv).size() >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t rows_before = read_rows(csv).size() - 1;
  CHECK(rows_before >= 1);
  // A kill mid-write can leave a partial last line; simulate one too.
  { std::ofstream(csv, std::ios::app) << "half a row,"; }

  BatchSpec spec;
  spec.inputs = {args[2], args[3]};
  spec.seeds = parse_seeds("1..4");
  spec.out_dir = d.string();
  spec.progress = false;
  const BatchSummary s = run_batch(spec, TerminationCondition());
  CHECK(s.skipped == rows_before);
  const auto rows = read_rows(csv);
  REQUIRE(rows.size() == 9);  // header + 8 runs
  std::set<std::string> keys;
  for (std::size_t r = 1; r < rows.size(); ++r) keys.insert(rows[r][0] + "#" + rows[r][1]);
  CHECK(keys.size() == 8);
  fs::remove_all(d);
}

TEST_CASE("batch: grid CBS rows name their algorithm - a default (auto) batch will not resume into them",
          "[batch]") {
  const fs::path d = fresh_dir("grid");
  BatchSpec spec = small_batch(d, 1);
  spec.inputs = {std::string(CECBS_SOURCE_DIR) + "/data/room4x4_2.yaml"};
  spec.seeds = parse_seeds("1");
  spec.overrides.set("algorithm", "grid-cbs");
  const BatchSummary s = run_batch(spec, TerminationCondition());
  CHECK(s.run == 1);
  const auto rows = read_rows(d / "results.csv");
  REQUIRE(rows.size() == 2);
  const std::size_t algorithm = column("algorithm");
  REQUIRE(rows[0][algorithm] == "algorithm");
  CHECK(rows[1][algorithm] == "grid-cbs");
  CHECK((rows[1][column("status")] == "solved" || rows[1][column("status")] == "solved_on_grid"));
  CHECK_FALSE(rows[1][column("sum_of_costs")].empty());  // sum_of_costs is reported either way
  spec.overrides.erase("algorithm");
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    Catch::Contains("holds grid-cbs runs; this batch runs auto: use another --csv"));
  fs::remove_all(d);
}

TEST_CASE("batch: pp rows name their algorithm and hold checked plans", "[batch][pp]") {
  const fs::path d = fresh_dir("pp");
  BatchSpec spec = small_batch(d, 1);
  spec.inputs = {std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml"};
  spec.seeds = parse_seeds("1..2");
  spec.overrides.set("algorithm", "pp");
  const BatchSummary s = run_batch(spec, TerminationCondition());
  CHECK(s.run == 2);
  CHECK(s.solved == 2);
  const auto rows = read_rows(d / "results.csv");
  REQUIRE(rows.size() == 3);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    CHECK(rows[r][column("status")] == "solved");
    CHECK(rows[r][column("algorithm")] == "pp");
    CHECK(rows[r][column("first_sum_of_costs")].empty());  // not an anytime run
  }
  spec.overrides.erase("algorithm");
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    Catch::Contains("holds pp runs; this batch runs auto: use another --csv"));
  fs::remove_all(d);
}

TEST_CASE("batch: anytime rows carry the first and the final cost and when each was found", "[batch][lns]") {
  const fs::path d = fresh_dir("anytime");
  BatchSpec spec = small_batch(d, 1);
  spec.inputs = {std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml"};
  spec.seeds = parse_seeds("1");
  spec.overrides.set("algorithm", "pp");
  spec.overrides.set("anytime", "true");
  spec.overrides.set("polish", "false");  // LNS alone, from the first plan as found
  spec.overrides.set("lns_iterations", "3");
  CHECK(run_batch(spec, TerminationCondition()).solved == 1);
  const auto rows = read_rows(d / "results.csv");
  REQUIRE(rows.size() == 2);
  const auto& row = rows[1];
  CHECK(row[column("settings")] == "time_limit=60 anytime=true polish=false lns_iterations=3");
  const double first = std::stod(row[column("first_sum_of_costs")]);
  const double last = std::stod(row[column("final_sum_of_costs")]);
  CHECK(last <= first);
  CHECK(last == Approx(std::stod(row[column("sum_of_costs")])));
  CHECK(std::stod(row[column("final_solution_time_s")]) >= std::stod(row[column("first_solution_time_s")]));
  fs::remove_all(d);
}

TEST_CASE("batch: rows record their configuration and overrides - other settings will not resume into them",
          "[batch]") {
  const fs::path d = fresh_dir("settings");
  BatchSpec spec = small_batch(d, 1);
  spec.inputs = {std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml"};
  spec.seeds = parse_seeds("1");
  spec.overrides.set("eta_max", "3000");
  spec.overrides.set("fit", "smoothing");
  CHECK(run_batch(spec, TerminationCondition()).run == 1);
  const auto rows = read_rows(d / "results.csv");
  REQUIRE(rows.size() == 2);
  CHECK(rows[0] == batch_csv_columns());
  REQUIRE(rows[0][column("settings")] == "settings");
  CHECK(rows[1][column("settings")] == "time_limit=60 eta_max=3000 fit=smoothing");
  // Without --config the one configuration is `default`, whose files carry no configuration name.
  CHECK(rows[1][column("config")] == "default");
  const std::string name = encoded(fs::path(spec.inputs[0]).replace_extension()) + "_seed1.yaml";
  CHECK(rows[1][column("solution")] == name);
  CHECK(fs::exists(d / name));
  // the same settings resume (nothing left to do), and put a recorded run's file in place when a kill
  // between its row's append and its rename left it pending; other settings are refused, naming both
  const auto before = contents(d);
  fs::rename(d / name, d / ("." + name + ".pending"));
  CHECK(run_batch(spec, TerminationCondition()).skipped == 1);
  CHECK(contents(d) == before);
  spec.overrides.set("time_limit", "30");
  spec.seeds = parse_seeds("1..2");
  CHECK_THROWS_WITH(
      run_batch(spec, TerminationCondition()),
      "CSV '" + (d / "results.csv").string() +
          "' holds runs made with the settings 'time_limit=60 eta_max=3000 fit=smoothing'; this "
          "batch runs with 'time_limit=30 eta_max=3000 fit=smoothing': give the same settings to "
          "resume it, or use another --csv");
  spec.overrides = {};
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()), Catch::Contains("this batch runs with 'none'"));
  CHECK(read_rows(d / "results.csv").size() == 2);  // nothing was run or appended
  fs::remove_all(d);
}

TEST_CASE("batch: rows record the agents and every setting they ran with - resume refuses a changed problem",
          "[batch]") {
  const fs::path d = fresh_dir("planner");
  const fs::path scenario = d / "swap.yaml";
  const std::string original = [] {
    std::ifstream in(std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  std::ofstream(scenario) << original << "planner: {eta_max: 4000}\n";
  BatchSpec spec = small_batch(d / "out", 1);
  spec.inputs = {scenario.string()};
  spec.seeds = parse_seeds("1");
  CHECK(run_batch(spec, TerminationCondition()).run == 1);
  auto rows = read_rows(d / "out" / "results.csv");
  REQUIRE(rows.size() == 2);
  REQUIRE(rows[0][column("agents")] == "agents");
  REQUIRE(rows[0][column("planner")] == "planner");
  CHECK(rows[1][column("agents")] == "2");
  // The scenario's own planner block is recorded, with the defaults and the flags.
  const std::string& planner = rows[1][column("planner")];
  CHECK(planner.find("eta_max=4000") != std::string::npos);
  CHECK(planner.find("time_limit=60") != std::string::npos);
  CHECK(planner.find("waiting=allowed") != std::string::npos);
  CHECK(planner.find("suboptimality=1") != std::string::npos);
  CHECK(planner.find("seed=") == std::string::npos);            // the seed has its own column
  CHECK(run_batch(spec, TerminationCondition()).skipped == 1);  // unchanged: nothing to do
  // An edited planner block makes the recorded row another experiment: refused, naming the setting.
  std::ofstream(scenario) << original << "planner: {eta_max: 3000}\n";
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    "CSV '" + (d / "out" / "results.csv").string() + "' holds the run of '" +
                        scenario.lexically_normal().string() +
                        "' seed 1, which ran with other settings than it would now: eta_max=4000 (now "
                        "eta_max=3000): give the batch a new --csv, or restore the scenario");
  // So does another agent list.
  std::ofstream(scenario) << original << "  - {name: a2, start: [100, 440], goal: [440, 100]}\n"
                          << "planner: {eta_max: 4000}\n";
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    Catch::Contains("seed 1, which ran with 2 agents, and the scenario now has 3"));
  CHECK(read_rows(d / "out" / "results.csv").size() == 2);  // nothing was run or appended
  fs::remove_all(d);
}

TEST_CASE("batch: scenarios whose solutions would share a name are refused, naming both, before any run",
          "[batch][errors]") {
  const fs::path d = fresh_dir("collide");
  const std::string scenario = std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml";
  fs::create_directories(d / "x");
  fs::copy_file(scenario, d / "x" / "a.yaml");
  fs::copy_file(scenario, d / "x_a.yaml");
  fs::copy_file(scenario, d / "x a.yaml");
  BatchSpec spec = small_batch(d / "out", 1);
  spec.inputs = {(d / "x_a.yaml").string(), (d / "x" / "a.yaml").string()};
  const std::string stem = encoded(d);
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    "batch: scenarios '" + (d / "x" / "a.yaml").string() + "' and '" +
                        (d / "x_a.yaml").string() + "' would write their solutions to the same files (" +
                        stem + "_x_a_seed<N>.yaml): rename one, or run them in separate batches");
  spec.inputs = {(d / "x_a.yaml").string(), (d / "x a.yaml").string()};
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    Catch::StartsWith("batch: scenarios '" + (d / "x a.yaml").string() + "' and '" +
                                      (d / "x_a.yaml").string() + "' would write"));
  CHECK(!fs::exists(d / "out"));
  // Apart, each runs.
  spec.inputs = {(d / "x_a.yaml").string()};
  spec.seeds = parse_seeds("1");
  CHECK(run_batch(spec, TerminationCondition()).run == 1);
  fs::remove_all(d);
}

TEST_CASE("batch: outputs that are inputs or cannot be written are refused before any run",
          "[batch][errors]") {
  const fs::path d = fresh_dir("outputs");
  const std::string scenario = (d / "s.yaml").string();
  fs::copy_file(std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml", scenario);
  BatchSpec spec = small_batch(d / "out", 1);
  spec.inputs = {scenario};
  spec.seeds = parse_seeds("1");
  spec.csv = scenario;
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    "batch: --csv '" + scenario + "' is the same file as the scenario '" + scenario +
                        "': refusing to overwrite an input");
  fs::create_directories(d / "out");
  spec.csv = (d / "out").string();
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    "batch: --csv: cannot write '" + spec.csv + "': it is a directory");
  spec.csv.clear();
  spec.out_dir = scenario;
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    "batch: -o '" + scenario + "' exists and is not a folder");
  // A second scenario lying where the first one's solution would go.
  spec.out_dir = (d / "out").string();
  const std::string in_the_way = (d / "out" / (encoded(d) + "_s_seed1.yaml")).string();
  fs::copy_file(scenario, in_the_way);
  spec.inputs = {scenario, in_the_way};
  CHECK_THROWS_WITH(run_batch(spec, TerminationCondition()),
                    "batch: the solution of '" + scenario + "' seed 1 '" + in_the_way +
                        "' is the same file as the scenario '" + in_the_way +
                        "': refusing to overwrite an input");
  CHECK(load_scenario(in_the_way).agents.size() == load_scenario(scenario).agents.size());
  CHECK(test::entries(d / "out") == 1);  // nothing was written: no CSV, no solution
  // The CSV may be a character device: appended to, never read back or renamed over.
  fs::remove(in_the_way);
  spec.inputs = {scenario};
  spec.csv = "/dev/null";
  CHECK(run_batch(spec, TerminationCondition()).run == 1);
  CHECK(fs::is_character_file("/dev/null"));
  CHECK(fs::exists(in_the_way));  // now the solution
  fs::remove_all(d);
}

TEST_CASE("batch: a scenario that cannot be read fails the batch, after the other runs complete",
          "[batch][errors]") {
  const fs::path dir = fresh_dir("bad_scenario");
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad)
      << "map: {bounds: [[0, 0], [10, 10]]}\nagents: [{name: a, start: [1, 1], goal: [9, 9], raduis: 1}]\n";
  const std::string good = std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml";
  const test::CommandRun r =
      test::cecbs_run("batch " + good + " " + bad.string() + " --seeds 1..2 -q -o " + (dir / "out").string());
  CHECK(r.status == 2);
  CHECK(r.err.find("(2 solved, 2 invalid input)") != std::string::npos);
  // The reason, once per scenario, with its file, line and field.
  const std::string reason = "error: " + bad.string() + ":2:49: agents[0].raduis: unknown key 'raduis'";
  const std::size_t at = r.err.find(reason);
  CHECK(at != std::string::npos);
  CHECK(r.err.find(reason, at + 1) == std::string::npos);
  const auto rows = read_rows(dir / "out" / "results.csv");
  REQUIRE(rows.size() == 5);  // the header and all four runs
  std::size_t solved = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) solved += rows[k][column("status")] == "solved";
  CHECK(solved == 2);
}

TEST_CASE("batch: --config runs every scenario and seed once per configuration, its flags over the batch's",
          "[batch]") {
  const fs::path dir = fresh_dir("configs");
  const std::string star = std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml";
  const std::string out = (dir / "out").string();
  const std::string cmd = "batch " + star + " -q -o " + out +
                          " --time-limit 5 --config 'pp:--algorithm pp' --config 'slow-1:--algorithm pp "
                          "--time-limit 4 --pp-order longest_first'";
  const test::CommandRun r = test::cecbs_run(cmd + " --seeds 1");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rows = read_rows(dir / "out" / "results.csv");
  REQUIRE(rows.size() == 3);
  REQUIRE(rows[0][2] == "config");  // right after seed
  std::map<std::string, std::vector<std::string>> by_config;
  for (std::size_t k = 1; k < rows.size(); ++k) by_config[rows[k][column("config")]] = rows[k];
  REQUIRE(by_config.size() == 2);
  CHECK(by_config["pp"][column("algorithm")] == "pp");
  CHECK(by_config["pp"][column("settings")] == "time_limit=5");
  CHECK(by_config["slow-1"][column("settings")] == "time_limit=4 pp_order=longest_first");
  const std::string stem = encoded(fs::path(star).replace_extension());
  CHECK(by_config["pp"][column("solution")] == stem + "_pp_seed1.yaml");
  CHECK(by_config["slow-1"][column("solution")] == stem + "_slow-1_seed1.yaml");
  CHECK(fs::exists(dir / "out" / (stem + "_pp_seed1.yaml")));
  CHECK(fs::exists(dir / "out" / (stem + "_slow-1_seed1.yaml")));
  CHECK(test::entries(dir / "out") == 3);
  // Resume is per (scenario, config, seed): a new seed runs in both, the old ones in neither.
  const test::CommandRun again = test::cecbs_run(cmd + " --seeds 1..2");
  INFO(again.err);
  CHECK(again.status == 0);
  CHECK(again.err.find("4 runs in this shard, 2 already in the CSV, 2 run now") != std::string::npos);
  // A configuration whose settings changed is refused by name.
  const test::CommandRun changed = test::cecbs_run(
      "batch " + star + " --seeds 1 -q -o " + out + " --time-limit 5 --config 'pp:--algorithm pp'" +
      " --config 'slow-1:--algorithm pp --time-limit 3 --pp-order longest_first'");
  CHECK(changed.status == 2);
  CHECK(changed.err.find(
            "holds runs of configuration slow-1 made with the settings 'time_limit=4 "
            "pp_order=longest_first'; this batch runs with 'time_limit=3 pp_order=longest_first'") !=
        std::string::npos);
  // The same configurations into another CSV would overwrite files results.csv's rows own: refused.
  const test::CommandRun other_csv =
      test::cecbs_run(cmd + " --seeds 1 --csv " + (dir / "other.csv").string());
  CHECK(other_csv.status == 2);
  CHECK(other_csv.err.find("', the solution of '" + star + "' config pp seed 1, exists and the CSV '" +
                           (dir / "other.csv").string() + "' has no row for it") != std::string::npos);
  CHECK(other_csv.err.find("; it records this run's seed and settings. Give this batch another -o") !=
        std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("batch: bad configurations are refused, naming them, before any run", "[batch][errors]") {
  const fs::path dir = fresh_dir("bad_configs");
  const std::string head = "batch " + std::string(CECBS_SOURCE_DIR) + "/data/swap_gap.yaml -q -o " +
                           (dir / "out").string() + " --config ";
  const auto refused = [&](const std::string& config, const std::string& message) {
    const test::CommandRun r = test::cecbs_run(head + config);
    INFO(config << " -> " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(message) != std::string::npos);
  };
  refused("'pp:--algoritm pp'",
          "error: configuration 'pp': unknown option '--algoritm' for batch (did you mean '--algorithm'?)");
  refused("'pp:--algorithm nope'", "error: configuration 'pp': --algorithm: ");
  refused("'x:--seed 3'",
          "error: configuration 'x': --seed is chosen per run by the batch (--seeds; one thread a "
          "run; no trees), not by a configuration");
  refused("'x:--threads 2'", "error: configuration 'x': --threads is chosen per run by the batch");
  refused("'a b:--algorithm pp'",
          "error: --config 'a b:--algorithm pp': configuration name 'a b' may hold only letters, digits, '_' "
          "and '-'");
  refused("':--algorithm pp'", "error: --config ':--algorithm pp': the configuration's name is empty");
  refused("pp", "error: --config 'pp': expected NAME:FLAGS");
  refused("'pp:--algorithm pp' --config 'pp:--algorithm cecbs'",
          "error: batch: configuration 'pp' is given twice: name each once");
  CHECK(!fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("batch: a CSV of an older cecbs, without the config column, is refused saying so",
          "[batch][errors]") {
  const fs::path d = fresh_dir("old_csv");
  std::vector<std::string> old = batch_csv_columns();
  old.erase(old.begin() + static_cast<std::ptrdiff_t>(column("config")));
  { std::ofstream(d / "results.csv") << csv_line(old); }
  BatchSpec spec = small_batch(d, 1);
  spec.seeds = parse_seeds("1");
  CHECK_THROWS_WITH(
      run_batch(spec, TerminationCondition()),
      Catch::StartsWith("CSV '" + (d / "results.csv").string() +
                        "' has other columns than this cecbs writes (it has no column config: an "
                        "older cecbs wrote it) (header: scenario,seed,status,"));
  fs::remove_all(d);
}

TEST_CASE("batch: a second batch with another --csv into the same -o is refused, the first's files intact",
          "[batch][errors]") {
  const fs::path dir = fresh_dir("no_overwrite");
  const std::string scenarios = std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml " + CECBS_SOURCE_DIR +
                                "/data/swap_gap.yaml --seeds 1..2 -q -o ";
  const std::string inputs = scenarios + (dir / "out").string();
  const test::CommandRun first =
      test::cecbs_run("batch " + inputs + " --csv " + (dir / "a.csv").string() + " --time-limit 5");
  REQUIRE(first.status == 0);
  const auto before = contents(dir / "out");
  REQUIRE(before.size() == 4);
  const test::CommandRun second =
      test::cecbs_run("batch " + inputs + " --csv " + (dir / "b.csv").string() + " --time-limit 4");
  CHECK(second.status == 2);
  const std::string file =
      (dir / "out" / (encoded(fs::path(CECBS_SOURCE_DIR) / "data" / "star3") + "_seed1.yaml")).string();
  CHECK(second.err.find("error: batch: '" + file + "', the solution of '" + CECBS_SOURCE_DIR +
                        "/data/star3.yaml' seed 1, exists and the CSV '" + (dir / "b.csv").string() +
                        "' has no row for it: another batch (another --csv, or a configuration of that name "
                        "with other flags) or another program wrote it; it records other settings than this "
                        "run's: time_limit=") != std::string::npos);
  CHECK(second.err.find("Give this batch another -o, or move the file away to run it here") !=
        std::string::npos);
  CHECK(contents(dir / "out") == before);
  CHECK(!fs::exists(dir / "b.csv"));  // refused before any run
  // With the same settings the files still belong to a.csv's rows, not to b.csv.
  const test::CommandRun same =
      test::cecbs_run("batch " + inputs + " --csv " + (dir / "b.csv").string() + " --time-limit 5");
  CHECK(same.status == 2);
  CHECK(same.err.find("' has no row for it") != std::string::npos);
  // Another -o keeps both.
  const test::CommandRun apart = test::cecbs_run("batch " + scenarios + (dir / "out4").string() + " --csv " +
                                                 (dir / "b.csv").string() + " --time-limit 4");
  CHECK(apart.status == 0);
  CHECK(contents(dir / "out") == before);
  CHECK(contents(dir / "out4").size() == 4);
  // The first batch itself still resumes: its files are its own rows'.
  const test::CommandRun resumed =
      test::cecbs_run("batch " + inputs + " --csv " + (dir / "a.csv").string() + " --time-limit 5");
  CHECK(resumed.status == 0);
  CHECK(resumed.err.find("4 already in the CSV, 0 run now") != std::string::npos);
  fs::remove_all(dir);
}

namespace {
// The cells of a plain summary table's line: its columns are apart by two spaces or more.
std::vector<std::string> table_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t at = 0;
  while (at < line.size()) {
    std::size_t end = line.find("  ", at);
    if (end == std::string::npos) end = line.size();
    cells.push_back(line.substr(at, end - at));
    at = line.find_first_not_of(' ', end);
  }
  return cells;
}

std::string decimals(double v, int n) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", n, v);
  return text;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}
}  // namespace

TEST_CASE(
    "batch: the summary per configuration has the figures of its CSV rows, at the end and from --summary",
    "[batch]") {
  const fs::path dir = fresh_dir("summary");
  const std::string csv = (dir / "out" / "results.csv").string();
  const test::CommandRun r = test::cecbs_run(
      "batch " + std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml " + CECBS_SOURCE_DIR +
      "/data/swap_gap.yaml --seeds 1..3 -q -o " + (dir / "out").string() +
      " --time-limit 5 --config 'pp:--algorithm pp' --config 'bad:--algorithm cecbs --eta-max 50'");
  CHECK(r.status == 2);  // the bad configuration's runs are invalid input
  // The figures computed here from the CSV, in the table's form.
  const auto rows = read_rows(csv);
  REQUIRE(rows.size() == 13);
  std::vector<std::vector<std::string>> expected{
      {"config", "solved", "median runtime [s]", "max runtime [s]", "median SoC/LB", "failures"}};
  for (const std::string config : {"pp", "bad"}) {
    std::vector<double> runtimes, ratios;
    std::size_t solved = 0, invalid = 0;
    for (std::size_t k = 1; k < rows.size(); ++k) {
      if (rows[k][column("config")] != config) continue;
      runtimes.push_back(std::stod(rows[k][column("runtime_s")]));
      if (rows[k][column("status")] == "solved") {
        ++solved;
        ratios.push_back(std::stod(rows[k][column("ratio")]));
      }
      invalid += rows[k][column("status")] == "invalid_input";
    }
    REQUIRE(runtimes.size() == 6);
    expected.push_back({config, std::to_string(solved) + "/6", decimals(median_of(runtimes), 3),
                        decimals(*std::max_element(runtimes.begin(), runtimes.end()), 3),
                        ratios.empty() ? "-" : decimals(median_of(ratios), 4),
                        invalid == 0 ? "-" : "invalid_input " + std::to_string(invalid)});
  }
  CHECK(expected[1][1] == "6/6");
  CHECK(expected[2][1] == "0/6");
  // At the end of the batch, on stderr after the counts.
  std::istringstream err(r.err);
  std::string line;
  std::getline(err, line);
  CHECK(line.rfind("batch: 12 runs in this shard", 0) == 0);
  std::string table;
  for (std::size_t k = 0; k < expected.size() && std::getline(err, line); ++k) {
    CHECK(table_cells(line) == expected[k]);
    table += line + '\n';
  }
  // Again from the CSV alone: the same table, and as Markdown.
  const test::CommandRun again = test::cecbs_run("batch --summary " + csv);
  CHECK(again.status == 0);
  CHECK(again.out == table);
  const test::CommandRun markdown = test::cecbs_run("batch --summary " + csv + " --markdown");
  CHECK(markdown.status == 0);
  std::string md;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    for (const std::string& cell : expected[k]) md += "| " + cell + " ";
    md += k == 0 ? "|\n|---|---|---|---|---|---|\n" : "|\n";
  }
  CHECK(markdown.out == md);
  CHECK(read_rows(csv).size() == 13);  // --summary runs nothing
  fs::remove_all(dir);
}

TEST_CASE("batch --summary: a CSV it cannot summarize is refused, naming it", "[batch][errors]") {
  const fs::path dir = fresh_dir("summary_errors");
  const std::string missing = (dir / "none.csv").string();
  test::CommandRun r = test::cecbs_run("batch --summary " + missing);
  CHECK(r.status == 2);
  CHECK(r.err == "error: batch --summary: cannot read the CSV '" + missing + "'\n");
  const std::string no_ratio = (dir / "no_ratio.csv").string();
  std::ofstream(no_ratio) << "scenario,seed,config,status,runtime_s\na.yaml,1,pp,solved,0.5\n";
  r = test::cecbs_run("batch --summary " + no_ratio);
  CHECK(r.status == 2);
  CHECK(r.err == "error: batch --summary: the CSV '" + no_ratio + "': no column ratio\n");
  r = test::cecbs_run("batch");
  CHECK(r.status == 2);
  CHECK(r.err == "error: batch: give the scenarios to run (INPUTS), or --summary CSV to summarize a batch\n");
  fs::remove_all(dir);
}

TEST_CASE("batch: a flag its configuration's algorithm does not read is refused before any run", "[batch]") {
  const fs::path dir = test::scratch_dir("test_batch", "unread_flag");
  const std::string scene = std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml";
  const std::string out = (dir / "out").string();
  test::CommandRun r =
      test::cecbs_run("batch " + scene + " --seeds 1 -q --algorithm grid-cbs --eta-max 100 -o " + out);
  CHECK(r.status == 2);
  CHECK(r.err == "error: --eta-max applies only to --algorithm auto, cecbs and pp\n");
  CHECK_FALSE(fs::exists(out));
  r = test::cecbs_run("batch " + scene +
                      " --seeds 1 -q --config p:'--algorithm pp' --config g:'--algorithm "
                      "grid-cbs --eta-max 100' -o " +
                      out);
  CHECK(r.status == 2);
  CHECK(r.err == "error: --config g: --eta-max applies only to --algorithm auto, cecbs and pp\n");
  CHECK_FALSE(fs::exists(out));
}
