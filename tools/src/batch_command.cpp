#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "cecbs/tools/batch.hpp"
#include "cecbs/tools/batch_merge.hpp"
#include "cecbs/tools/batch_summary.hpp"
#include "cecbs/tools/commands.hpp"
#include "interrupt.hpp"
#include "option_checks.hpp"

namespace cecbs::tools {

namespace {
struct BatchOptions {
  std::vector<std::string> inputs;
  std::string seeds = "1";
  std::string shard = "1/1";
  std::string out_dir = "batch_out";
  std::string csv;
  int jobs = 0;
  bool quiet = false;
  std::vector<std::string> configs;  // NAME:FLAGS
  std::string summary_csv;           // --summary: print its summary, run nothing
  std::string merge_csv;             // --merge: join the CSVs given as INPUTS into it, run nothing
  bool markdown = false;
  SettingOverrides overrides;
};

int run_merge(const BatchOptions& opt) {
  if (opt.inputs.empty()) {
    std::cerr << "error: batch --merge: give the CSVs to merge (INPUTS), e.g. batch --merge all.csv "
                 "shard1.csv shard2.csv\n";
    return 2;
  }
  try {
    const std::size_t rows = merge_batch_csvs(opt.inputs, opt.merge_csv);
    if (!opt.quiet)
      std::cerr << "batch --merge: " << rows << " rows of " << opt.inputs.size() << " CSVs into '"
                << opt.merge_csv << "'\n";
  } catch (const std::exception& e) {
    std::cerr << "error: batch --merge: " << e.what() << '\n';
    return 2;
  }
  return 0;
}

// --summary and --merge run nothing, so a run's option beside them would be
// ignored: the first such option given, or "" (--markdown belongs to --summary).
std::string ignored_option(const CLI::App& sub, bool merge) {
  for (const CLI::Option* o : sub.get_options()) {
    if (o->count() == 0) continue;
    const bool used = o->check_name("inputs") || o->check_name("--summary") || o->check_name("--merge") ||
                      o->check_name("--quiet") || o->check_name("--help") ||
                      (!merge && o->check_name("--markdown"));
    if (!used) return o->get_name();
  }
  return "";
}

int run_batch_command(BatchOptions& opt, const CLI::App& sub) {
  for (const auto& [mode, active] :
       {std::pair{"--merge", !opt.merge_csv.empty()}, std::pair{"--summary", !opt.summary_csv.empty()}}) {
    if (!active) continue;
    const std::string extra = ignored_option(sub, std::string(mode) == "--merge");
    if (extra.empty()) break;
    std::cerr << "error: batch " << mode << ": " << extra << " does not apply: " << mode
              << " only reads CSVs and runs nothing\n";
    return 2;
  }
  if (!opt.merge_csv.empty()) return run_merge(opt);
  if (!opt.summary_csv.empty()) {
    try {
      std::cout << summary_table(summarize_csv(opt.summary_csv), opt.markdown);
    } catch (const std::invalid_argument& e) {
      std::cerr << "error: batch --summary: " << e.what() << '\n';
      return 2;
    }
    return 0;
  }
  if (opt.inputs.empty()) {
    std::cerr << "error: batch: give the scenarios to run (INPUTS), or --summary CSV to summarize a batch\n";
    return 2;
  }
  BatchSpec spec;
  try {
    spec.inputs = opt.inputs;
    spec.seeds = parse_seeds(opt.seeds);
    std::tie(spec.shard_index, spec.shard_count) = parse_shard(opt.shard);
    for (const std::string& c : opt.configs) spec.configs.push_back(parse_batch_config(c));
    expand_inputs(spec.inputs);  // report bad inputs before any work
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  spec.out_dir = opt.out_dir;
  spec.csv = opt.csv;
  spec.jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  spec.progress = !opt.quiet;
  spec.overrides = opt.overrides;
  const TerminationCondition stop = TerminationCondition::cancel_flag(install_interrupt_flag());
  const BatchSummary s = run_batch(spec, stop);
  std::cerr << "batch: " << s.total << " runs in this shard, " << s.skipped << " already in the CSV, "
            << s.run << " run now (" << s.solved << " solved, " << s.invalid << " invalid input)"
            << (s.interrupted ? "; interrupted: run again to resume" : "") << '\n';
  std::cerr << summary_table(summarize_rows(batch_csv_columns(), s.rows), opt.markdown);
  // The other runs are done and recorded; a scenario that could not be read fails the batch.
  for (const std::string& reason : s.invalid_reasons) std::cerr << "error: " << reason << '\n';
  if (s.interrupted) return 1;
  return s.invalid > 0 ? 2 : 0;
}
}  // namespace

Command add_batch_command(CLI::App& app) {
  auto opt = std::make_shared<BatchOptions>();
  CLI::App* sub = app.add_subcommand("batch",
                                     "Solve many scenarios x configurations x seeds; one "
                                     "solution per run, one CSV row per run, a summary per "
                                     "configuration");
  CLI::Option* inputs =
      sub->add_option("inputs", opt->inputs, "Scenario files, folders (their *.yaml) or glob patterns");
  sub->add_option("--seeds", opt->seeds, "Seeds of the runs: 1..10, 3, 1,2,7 (each run's seed)")
      ->capture_default_str();
  sub->add_option("-o,--out", opt->out_dir, "Output folder for solutions")
      ->capture_default_str()
      ->check(output_path_check());
  sub->add_option("--csv", opt->csv,
                  "CSV file (default OUT/results.csv); rows already in it are "
                  "not run again")
      ->check(output_path_check());
  sub->add_option("-j,--jobs", opt->jobs, "Worker threads (0 = every core)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--shard", opt->shard, "Run the K-th of N deterministic slices: K/N")
      ->capture_default_str();
  sub->add_option("--config", opt->configs,
                  "A named configuration, NAME:FLAGS in one argument, FLAGS this command's planner flags, "
                  "e.g. pp:\"--algorithm pp --time-limit 20\"; repeatable: every scenario and seed runs "
                  "once per configuration, with its flags over the batch's own (without any: one "
                  "configuration, default)")
      ->type_name("NAME:FLAGS")
      ->allow_extra_args(false);  // one NAME:FLAGS a --config; the words after it are inputs
  sub->add_option("--summary", opt->summary_csv,
                  "Print the per-configuration summary of a batch's CSV (solved/runs, median and max "
                  "runtime, median SoC/LB, failures by status) and run nothing")
      ->type_name("CSV")
      ->excludes(inputs);
  sub->add_option("--merge", opt->merge_csv,
                  "Join the CSVs given as INPUTS (a batch's shards) into this CSV, each run once, in the "
                  "batch's order, and run nothing")
      ->type_name("CSV")
      ->excludes("--summary")
      ->check(output_path_check());
  sub->add_flag("--markdown", opt->markdown, "Print the summary as a Markdown table");
  sub->add_flag("-q,--quiet", opt->quiet, "No progress lines");
  add_setting_overrides(*sub, opt->overrides, /*for_batch=*/true);
  return [sub, opt]() -> int { return sub->parsed() ? run_batch_command(*opt, *sub) : -1; };
}

}  // namespace cecbs::tools
