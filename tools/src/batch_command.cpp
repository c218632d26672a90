#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "cecbs/tools/batch.hpp"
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
  SettingOverrides overrides;
};

int run_batch_command(BatchOptions& opt) {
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
  // The other runs are done and recorded; a scenario that could not be read fails the batch.
  for (const std::string& reason : s.invalid_reasons) std::cerr << "error: " << reason << '\n';
  if (s.interrupted) return 1;
  return s.invalid > 0 ? 2 : 0;
}
}  // namespace

Command add_batch_command(CLI::App& app) {
  auto opt = std::make_shared<BatchOptions>();
  CLI::App* sub = app.add_subcommand("batch",
                                     "Solve many scenarios x seeds; one solution "
                                     "per run, one CSV row per run");
  sub->add_option("inputs", opt->inputs, "Scenario files, folders (their *.yaml) or glob patterns")
      ->required();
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
                  "A named configuration, NAME:FLAGS with FLAGS this command's planner flags, e.g. "
                  "pp:\"--algorithm pp\" (repeatable; each run of every scenario and seed once per "
                  "configuration, its flags over the batch's own; without any, one named default)")
      ->type_name("NAME:FLAGS")
      ->allow_extra_args(false);  // one NAME:FLAGS a --config; the words after it are inputs
  sub->add_flag("-q,--quiet", opt->quiet, "No progress lines");
  add_setting_overrides(*sub, opt->overrides, /*for_batch=*/true);
  return [sub, opt]() -> int { return sub->parsed() ? run_batch_command(*opt) : -1; };
}

}  // namespace cecbs::tools
