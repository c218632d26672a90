#pragma once
// `cecbs batch`: many scenarios x named configurations x seeds, on worker
// threads, one solution file per run and one CSV row per run.
//  - A configuration is a name and overrides given over the batch's own; without
//    any, the batch has one, `default`, with none of its own.
//  - Resumable: a (scenario, config, seed) already in the CSV is not run again.
//    Each row records its configuration, algorithm and the overrides it ran with
//    (column `settings`); a CSV whose rows of a configuration of this batch ran
//    with another algorithm or other overrides is refused. Rows of
//    configurations this batch does not name are kept and left alone.
//  - Nothing is overwritten: before any run, a run whose solution file exists
//    but is not recorded for it in the CSV is refused (std::invalid_argument
//    naming the file and what it records). A solution is written under a
//    hidden pending name and renamed once its row is appended.
//  - Rows are appended atomically (one write(2) of a whole line on an O_APPEND
//    descriptor, then fsync), so killing the batch loses at most the runs in flight.
//  - Sharding: run k (in the order: sorted scenarios, then configurations and
//    seeds as given) belongs to shard (k mod N) + 1 of N, so shards are
//    disjoint, cover everything, and merge_batch_csvs (batch_merge.hpp) joins their CSVs.
//  - Each run gets its own time limit; a run cancelled by Ctrl-C is not recorded.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cecbs/tools/checked_solve.hpp"

namespace cecbs::tools {

struct BatchConfig {
  std::string name;            // letters, digits, '_' and '-'; unique in a batch
  SettingOverrides overrides;  // over the batch's own, for this configuration's runs
};

// "NAME:FLAGS", e.g. `pp:--algorithm pp --time-limit 20`: FLAGS are the batch's
// own override flags (add_setting_overrides for a batch), split as a shell
// splits words. Throws std::invalid_argument naming the configuration for a bad
// name, an unknown flag (with the nearest one) or a bad value.
BatchConfig parse_batch_config(const std::string& text);
// Why `name` cannot name a configuration, or "" when it can.
std::string batch_config_name_problem(const std::string& name);

// The name of the one configuration of a batch given none. Its solution files
// carry no configuration in their names (<stem>_seed<N>.yaml).
inline const char* const default_config_name = "default";

struct BatchSpec {
  std::vector<std::string> inputs;   // files, folders (their *.yaml) or glob patterns
  std::vector<std::uint64_t> seeds;  // e.g. parse_seeds("1..10")
  std::string out_dir;               // solutions go here
  std::string csv;                   // default: out_dir/results.csv
  int jobs = 1;                      // worker threads
  int shard_index = 1;               // K of K/N (1-based)
  int shard_count = 1;               // N
  bool progress = true;              // progress lines on stderr
  SettingOverrides overrides;        // applied to every run (seed is set per run)
  std::vector<BatchConfig> configs;  // empty: one, default_config_name, with no overrides of its own
};

struct BatchSummary {
  std::size_t total = 0;    // runs in this shard
  std::size_t skipped = 0;  // already in the CSV
  std::size_t run = 0;      // run now and recorded
  std::size_t solved = 0;   // of those run now
  std::size_t invalid = 0;  // scenarios that failed to load (recorded as invalid_input)
  // Why each of those failed (the reader's message, with file and line), each
  // reason once per scenario however many configurations and seeds met it, in
  // the order of the sorted inputs.
  std::vector<std::string> invalid_reasons;
  bool interrupted = false;
  // The CSV rows of this shard's runs, recorded before or run now, in the order
  // of the runs (batch_summary.hpp summarizes them).
  std::vector<std::vector<std::string>> rows;
};

// "1..10", "3", "1,2,7", "1..3,9" -> seeds. Throws std::invalid_argument on bad text.
std::vector<std::uint64_t> parse_seeds(const std::string& text);
// "K/N" with 1 <= K <= N. Throws std::invalid_argument on bad text.
std::pair<int, int> parse_shard(const std::string& text);
// Expands inputs into a sorted list of scenario files. Throws std::invalid_argument
// naming an input that matches nothing.
std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs);

// The CSV header (also the column order of every row).
const std::vector<std::string>& batch_csv_columns();

// One run of a batch as plain data, so that another thread, process or machine
// can make it (the Python module's cecbs.batch sends these to an executor).
struct BatchRun {
  std::string scenario;  // the path as expand_inputs gives it
  std::string config;    // its configuration's name
  std::uint64_t seed = 0;
  SettingOverrides overrides;  // every override in force: the batch's, the configuration's over them
  std::string solution;        // its solution's file name in the output folder
  std::string algorithm;       // its row's fields `algorithm` and `settings`
  std::string settings;
};

// A batch checked and ready to run: every check run_batch makes before any run
// has passed (names, outputs, the CSV's columns and recorded settings, no
// overwrite), and recorded rows whose solution was still pending are in place.
struct BatchPlan {
  std::string out_dir;
  std::string csv;
  std::vector<BatchRun> todo;  // the runs not in the CSV yet, in the batch's order
  std::size_t total = 0;       // runs in this shard
  // Every run of this shard in the batch's order, each with its recorded CSV
  // row, or with none for a run of `todo`.
  std::vector<std::pair<BatchRun, std::vector<std::string>>> shard;
};

// Throws std::invalid_argument for everything run_batch refuses before any run.
BatchPlan plan_batch(const BatchSpec& spec);

struct BatchRowResult {
  Solution solution;             // status Cancelled when `stop` fired first: nothing to record
  std::vector<std::string> row;  // its CSV fields (batch_csv_columns); empty when cancelled
};

// Reads the scenario, resolves the run's settings (one thread) and solves it
// with solve_checked (a plan called solved has passed the validator), its time
// limit counted from before the reading; a scenario or setting that cannot be
// read or resolved is a row `invalid_input` with the reason as its message.
// Writes nothing.
BatchRowResult run_batch_row(const BatchRun& run, const TerminationCondition& stop);

// Records runs into a batch's output: the solution under a hidden pending name,
// then its row appended to the CSV (one write(2) of a whole line on an O_APPEND
// descriptor, then fsync; the header first into a new CSV), then the solution
// renamed to its name, so a kill never leaves a solution without its row.
// Thread-safe. Throws std::runtime_error when a file cannot be written.
class BatchRecorder {
 public:
  BatchRecorder(std::string out_dir, const std::string& csv);
  ~BatchRecorder();
  BatchRecorder(const BatchRecorder&) = delete;
  BatchRecorder& operator=(const BatchRecorder&) = delete;
  void record(const std::string& solution_name, const std::string& solution_yaml,
              const std::vector<std::string>& row);

 private:
  class Appender;
  std::string out_dir_;
  std::unique_ptr<Appender> csv_;
};

// The rows of plan.shard in its order: each recorded one, else the one of
// `made` (rows of run_batch_row) for its (scenario, config, seed); a run with
// neither is left out (not run: interrupted).
std::vector<std::vector<std::string>> shard_rows(const BatchPlan& plan,
                                                 const std::vector<std::vector<std::string>>& made);

BatchSummary run_batch(const BatchSpec& spec, const TerminationCondition& stop);

}  // namespace cecbs::tools
