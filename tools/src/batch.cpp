#include "cecbs/tools/batch.hpp"

#include <fcntl.h>
#include <glob.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <tuple>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/atomic_write.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "csv.hpp"
#include "output_check.hpp"

namespace fs = std::filesystem;

namespace cecbs::tools {

namespace {

std::uint64_t parse_u64(const std::string& s, const std::string& whole) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("bad seed list '" + whole + "': '" + s + "' is not a non-negative integer");
  std::uint64_t value = 0;
  if (std::from_chars(s.data(), s.data() + s.size(), value).ec != std::errc())
    throw std::invalid_argument("bad seed list '" + whole + "': '" + s + "' is more than " +
                                std::to_string(std::numeric_limits<std::uint64_t>::max()));
  return value;
}

// A configuration as its runs use it: every override in force (the batch's,
// then the configuration's over them).
struct Config {
  std::string name;
  SettingOverrides overrides;
};

// "'a.yaml' seed 1", or "'a.yaml' config pp seed 1" in a batch of configurations.
std::string run_label(const BatchRun& run) {
  const std::string config = run.config == default_config_name ? "" : " config " + run.config;
  return "'" + run.scenario + "'" + config + " seed " + std::to_string(run.seed);
}

// A run's solution file is "<stem>_<config>_seed<N>.yaml", "<stem>_seed<N>.yaml"
// for the configuration `default`; different scenarios may share a stem
// (x/a.yaml, x_a.yaml, "x a.yaml"), which check_distinct_names refuses.
std::string solution_stem(const std::string& scenario) {
  std::string stem = fs::path(scenario).lexically_normal().replace_extension().string();
  for (char& c : stem)
    if (c == '/' || c == '\\' || c == ':' || c == ' ') c = '_';
  while (!stem.empty() && (stem.front() == '_' || stem.front() == '.')) stem.erase(stem.begin());
  return stem;
}

// The name of a (scenario, configuration)'s solutions up to "_seed<N>.yaml".
std::string solution_prefix(const std::string& scenario, const std::string& config) {
  return solution_stem(scenario) + (config == default_config_name ? "" : "_" + config);
}

std::string solution_name(const std::string& scenario, const std::string& config, std::uint64_t seed) {
  return solution_prefix(scenario, config) + "_seed" + std::to_string(seed) + ".yaml";
}

// The seed is the digits after the last "_seed", so two names are equal
// exactly when their prefixes and seeds are: two (scenario, configuration)s with
// one prefix would overwrite each other's solutions for every seed.
void check_distinct_names(const std::vector<std::string>& files, const std::vector<Config>& configs) {
  std::map<std::string, std::pair<const std::string*, const std::string*>> owner;
  for (const std::string& f : files)
    for (const Config& c : configs) {
      const auto [it, fresh] = owner.emplace(solution_prefix(f, c.name), std::pair{&f, &c.name});
      if (fresh) continue;
      const auto& [f0, c0] = it->second;
      const std::string files_of =
          " would write their solutions to the same files (" + it->first + "_seed<N>.yaml): rename ";
      if (*c0 == c.name)
        throw std::invalid_argument("batch: scenarios '" + *f0 + "' and '" + f + "'" + files_of +
                                    "one, or run them in separate batches");
      throw std::invalid_argument("batch: scenario '" + *f0 + "' in configuration " + *c0 + " and '" + f +
                                  "' in configuration " + c.name + files_of +
                                  "a configuration or a scenario");
    }
}

// The configurations of a batch, each with every override in force.
std::vector<Config> configs_of(const BatchSpec& spec) {
  if (spec.configs.empty()) return {{default_config_name, spec.overrides}};
  std::vector<Config> out;
  std::set<std::string> names;
  for (const BatchConfig& c : spec.configs) {
    if (const std::string problem = batch_config_name_problem(c.name); !problem.empty())
      throw std::invalid_argument("batch: " + problem);
    if (!names.insert(c.name).second)
      throw std::invalid_argument("batch: configuration '" + c.name + "' is given twice: name each once");
    Config merged{c.name, spec.overrides};
    for (const SettingOverride& e : c.overrides.entries())
      merged.overrides.set(e.key, e.text, "--config " + c.name + ": " + e.origin);
    out.push_back(std::move(merged));
  }
  return out;
}

// A character device or a FIFO (/dev/null, a pipe): appended to, never read back.
bool is_stream(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  return fs::is_character_file(st) || fs::is_fifo(st);
}

void make_out_dir(const std::string& dir) {
  if (dir.empty()) throw std::invalid_argument("batch: the output folder (-o) is empty");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::invalid_argument("batch: -o '" + dir + "' exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec)
    throw std::invalid_argument("batch: cannot create the output folder '" + dir + "': " + ec.message());
}

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

// What the rows of one batch have in common, whoever wrote them: the algorithm
// (its own column) and the settings text below.
struct RowKind {
  std::string algorithm;
  std::string settings;
};

// The overrides every run of the batch shares, as one CSV field
// ("time_limit=60 eta_max=200"; "none" without any), each value in its
// canonical text, in registry order. The algorithm has its own column; the
// seed, threads and keep_tree are chosen per run or change no result, so none
// is part of it.
std::string overrides_text(const SettingOverrides& o) {
  std::string out;
  for (const SettingOverride& e : o.entries()) {
    if (e.key == "algorithm" || find_setting(e.key)->per_run) continue;
    SolverSettings one;
    apply_setting(one, e.key, RawSetting{e.text, SourceMark{e.origin}});
    out += (out.empty() ? "" : " ") + e.key + "=" + setting_text(one, e.key);
  }
  return out.empty() ? "none" : out;
}

// The algorithm the overrides choose, in its canonical text (a quoted "pp" is
// pp), for the CSV column `algorithm`; the default's without one.
std::string algorithm_text(const SettingOverrides& o) {
  SolverSettings one;
  for (const SettingOverride& e : o.entries())
    if (e.key == "algorithm") apply_setting(one, e.key, RawSetting{e.text, SourceMark{e.origin}});
  return setting_text(one, "algorithm");
}

// Two settings fields of the CSV name the same overrides, in any order.
bool same_overrides(const std::string& a, const std::string& b) {
  auto words = [](const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out{std::istream_iterator<std::string>(in),
                                 std::istream_iterator<std::string>()};
    std::sort(out.begin(), out.end());
    return out;
  };
  return words(a) == words(b);
}

// Every setting a run solves with, whichever gave it (flag, the scenario's
// planner block, the default), in force (settings_in_force), as "key=value" in
// registry order, for the CSV column `planner`. The seed has its own column;
// threads (always 1 in a batch) and keep_tree (drawing only) change no result.
std::string planner_text(const SolverSettings& settings, std::size_t agents) {
  std::string out;
  for (const auto& [key, value] : settings_in_force(settings, agents))
    if (!find_setting(key)->per_run) out += (out.empty() ? "" : " ") + key + "=" + value;
  return out;
}

// What one run's row records about its problem: the agents and `planner`
// (both empty for a scenario that cannot be read or resolved).
struct RunSetup {
  std::string agents;
  std::string planner;
};

RunSetup setup_of(const Scenario& scenario, const SolverSettings& settings) {
  return {std::to_string(scenario.agents.size()), planner_text(settings, scenario.agents.size())};
}

// The setup a run would have now, for comparing with a recorded row.
RunSetup current_setup(const std::string& scenario_path, const SettingOverrides& overrides) {
  try {
    const Scenario scenario = load_scenario(scenario_path);
    return setup_of(scenario, resolve_settings(scenario, overrides));
  } catch (const std::exception&) {
    return {};  // recorded as invalid_input, with nothing to compare
  }
}

// "eta_max=5000 (now eta_max=3000)": the first setting in which two planner texts differ.
std::string first_difference(const std::string& recorded, const std::string& now) {
  std::istringstream a(recorded), b(now);
  std::string x, y;
  while (true) {
    const bool more_a = static_cast<bool>(a >> x);
    const bool more_b = static_cast<bool>(b >> y);
    if (!more_a && !more_b) return "";
    if (!more_a) x = "(nothing)";
    if (!more_b) y = "(nothing)";
    if (x != y || !more_a || !more_b) return x + " (now " + y + ")";
  }
}

std::size_t column_of(const std::string& name) {
  const auto& cols = batch_csv_columns();
  return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
}

std::vector<std::string> csv_row(const BatchRun& run, const Solution& sol, const RunSetup& setup) {
  // A grid CBS plan with bodies in contact still has its costs (for comparison).
  const bool solved = has_plan(sol.status);
  // An anytime run's first plan and its last improvement (empty for the other runs).
  const bool curve = solved && !sol.cost_curve.empty();
  return {run.scenario,
          std::to_string(run.seed),
          run.config,
          std::string(to_string(sol.status)),
          solved && sol.sum_of_costs ? fmt(*sol.sum_of_costs) : "",
          solved && sol.makespan ? fmt(*sol.makespan) : "",
          fmt(sol.runtime_s),
          fmt(sol.counter("high_level_expanded").value_or(0.0)),
          fmt(sol.counter("low_level_calls").value_or(0.0)),
          fmt(sol.counter("rrt_nodes").value_or(0.0)),
          fmt(sol.counter("lower_bound").value_or(0.0)),
          solved ? fmt(sol.counter("ratio").value_or(0.0)) : "",
          curve ? fmt(sol.cost_curve.front().sum_of_costs) : "",
          curve ? fmt(sol.cost_curve.front().time_s) : "",
          curve ? fmt(sol.cost_curve.back().sum_of_costs) : "",
          curve ? fmt(sol.cost_curve.back().time_s) : "",
          run.solution,
          run.algorithm,
          run.settings,
          setup.agents,
          setup.planner};
}

// (scenario, config, seed)s already recorded in an existing CSV, with the
// solution file each row names. A last line cut short by a kill (no newline) is
// ignored, and the file is truncated before it. A CSV with other columns, or
// with rows of a configuration of `kinds` that ran with another algorithm or
// other settings, is refused: resuming into it would mix runs that are not
// comparable. Rows of other configurations are kept as they are.
struct RecordedRun {
  RunSetup setup;
  std::vector<std::string> fields;  // the whole row
};
using RunKey = std::tuple<std::string, std::string, std::uint64_t>;  // scenario, config, seed
using RecordedRuns = std::map<RunKey, RecordedRun>;

RecordedRuns recorded_runs(const std::string& path, const std::map<std::string, RowKind>& kinds) {
  RecordedRuns done;
  if (!fs::exists(path) || is_stream(path)) return done;
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t last_nl = text.rfind('\n');
  const std::size_t keep = (last_nl == std::string::npos) ? 0 : last_nl + 1;
  if (keep < text.size()) {
    fs::resize_file(path, keep);
    text.resize(keep);
  }
  std::istringstream lines(text);
  std::string line;
  bool header = true;
  const std::size_t config_col = column_of("config");
  const std::size_t algorithm_col = column_of("algorithm");
  const std::size_t settings_col = column_of("settings");
  const std::size_t agents_col = column_of("agents");
  const std::size_t planner_col = column_of("planner");
  while (std::getline(lines, line)) {
    const std::vector<std::string> fields = parse_csv_line(line);
    if (header) {
      header = false;
      if (fields != batch_csv_columns()) {
        const bool has_config = std::find(fields.begin(), fields.end(), "config") != fields.end();
        throw std::invalid_argument(
            "CSV '" + path + "' has other columns than this cecbs writes" +
            (has_config ? "" : " (it has no column config: an older cecbs wrote it)") + " (header: " + line +
            "); use a new --csv");
      }
      continue;
    }
    if (fields.size() <= planner_col) continue;  // not a row of ours
    const auto kind = kinds.find(fields[config_col]);
    // One configuration's message as before for the batch without configurations.
    const std::string of_config =
        kinds.size() == 1 && kind != kinds.end() && kind->first == default_config_name
            ? ""
            : " of configuration " + fields[config_col];
    if (kind != kinds.end() && fields[algorithm_col] != kind->second.algorithm)
      throw std::invalid_argument("CSV '" + path + "' holds " + fields[algorithm_col] + " runs" + of_config +
                                  "; this batch runs " + kind->second.algorithm + ": use another --csv");
    if (kind != kinds.end() && !same_overrides(fields[settings_col], kind->second.settings))
      throw std::invalid_argument("CSV '" + path + "' holds runs" + of_config + " made with the settings '" +
                                  fields[settings_col] + "'; this batch runs with '" + kind->second.settings +
                                  "': give the same settings to resume it, or use another --csv");
    try {
      done[{fields[0], fields[config_col], std::stoull(fields[1])}] = {
          {fields[agents_col], fields[planner_col]}, fields};
    } catch (const std::exception&) {
      continue;  // not a row of ours
    }
  }
  return done;
}

// A recorded row is a result of this batch only if its run would solve the same
// problem with the same settings now; else resuming would mix runs that are not
// comparable (the scenario's planner block, its agents or cecbs's defaults changed).
void check_same_setup(const std::string& csv, const BatchRun& run, const RunSetup& recorded,
                      const RunSetup& now) {
  const std::string row = "CSV '" + csv + "' holds the run of " + run_label(run) + ", which";
  const std::string fix = ": give the batch a new --csv, or restore the scenario";
  if (recorded.agents != now.agents) {
    const std::string why = recorded.agents.empty() ? " could not be read when it ran, and now can"
                            : now.agents.empty()    ? " ran, and the scenario can no longer be read"
                                                    : " ran with " + recorded.agents +
                                                       " agents, and the scenario now has " + now.agents;
    throw std::invalid_argument(row + why + fix);
  }
  if (recorded.planner != now.planner)
    throw std::invalid_argument(row + " ran with other settings than it would now: " +
                                first_difference(recorded.planner, now.planner) + fix);
}

// Before any run: the CSV and every solution file can be written, and none of
// them is one of the scenarios.
void check_outputs_of(const std::vector<BatchRun>& runs, const std::string& out_dir, const std::string& csv,
                      const std::vector<std::string>& files) {
  std::vector<NamedPath> outputs{{"--csv", csv}};
  for (const BatchRun& r : runs)
    outputs.push_back({"the solution of " + run_label(r), (fs::path(out_dir) / r.solution).string()});
  std::vector<NamedPath> inputs;
  for (const std::string& f : files) inputs.push_back({"the scenario", f});
  try {
    check_outputs(outputs, inputs);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("batch: ") + e.what());
  }
}

// Where a run's solution waits until its row is in the CSV: beside it, hidden.
// Renamed to its name after the row is appended, so a kill never leaves a
// solution file without its row (it may leave a row whose file is still
// pending, which resuming renames into place).
fs::path pending_path(const std::string& out_dir, const std::string& name) {
  return fs::path(out_dir) / ("." + name + ".pending");
}

// "time_limit=10 (this run: 20)": each setting this run would use that the
// solution file records with another value, and its seed when that differs.
std::string recorded_differences(const Solution& sol, const BatchRun& run, const RunSetup& now) {
  std::string out;
  auto add = [&out](const std::string& text) { out += (out.empty() ? "" : ", ") + text; };
  if (sol.seed != run.seed)
    add("seed=" + (sol.seed ? std::to_string(*sol.seed) : std::string("none")) +
        " (this run: " + std::to_string(run.seed) + ")");
  std::istringstream words(now.planner);
  std::string word;
  while (words >> word) {
    const std::size_t eq = word.find('=');
    const std::string key = word.substr(0, eq);
    for (const auto& [k, v] : sol.settings)
      if (k == key && v != word.substr(eq + 1)) add(k + "=" + v + " (this run: " + word.substr(eq + 1) + ")");
  }
  return out;
}

// Before any run: no run may overwrite a solution file this batch's CSV does
// not record for that run; another configuration of the same name, another
// CSV or another tool wrote it, and its row elsewhere would then describe
// another plan than the file. A file pending (not yet renamed) is this batch's own.
void check_no_overwrite(const std::vector<BatchRun>& todo, const std::string& out_dir,
                        const std::string& csv) {
  for (const BatchRun& r : todo) {
    const fs::path path = fs::path(out_dir) / r.solution;
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    std::string owner;
    try {
      const Solution sol = read_solution(path.string());
      const std::string differences = recorded_differences(sol, r, current_setup(r.scenario, r.overrides));
      owner = differences.empty() ? "it records this run's seed and settings"
                                  : "it records other settings than this run's: " + differences;
    } catch (const std::exception&) {
      owner = "it is no solution cecbs can read";
    }
    throw std::invalid_argument(
        "batch: '" + path.string() + "', the solution of " + run_label(r) + ", exists and the CSV '" + csv +
        "' has no row for it: another batch (another --csv, or a configuration of that "
        "name with other flags) or another program wrote it; " +
        owner + ". Give this batch another -o, or move the file away to run it here");
  }
}

class Progress {
 public:
  Progress(std::size_t total, bool enabled) : total_(total), enabled_(enabled) {}
  void done(bool solved) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (solved) ++solved_;
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left =
        done_ > 0 ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0.0;
    std::fprintf(stderr, "[%zu/%zu] solved %zu, elapsed %.1f s, about %.1f s left\n", done_, total_, solved_,
                 elapsed, left);
  }
  std::size_t solved() const { return solved_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  bool enabled_;
  std::size_t done_ = 0;
  std::size_t solved_ = 0;
  Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
};

}  // namespace

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const std::size_t dots = part.find("..");
    if (dots == std::string::npos) {
      seeds.push_back(parse_u64(part, text));
      continue;
    }
    const std::uint64_t lo = parse_u64(part.substr(0, dots), text);
    const std::uint64_t hi = parse_u64(part.substr(dots + 2), text);
    if (hi < lo) throw std::invalid_argument("bad seed list '" + text + "': range " + part + " is empty");
    if (hi - lo > 1000000)
      throw std::invalid_argument("bad seed list '" + text + "': range " + part + " too long");
    for (std::uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
  }
  if (seeds.empty()) throw std::invalid_argument("bad seed list '" + text + "': no seeds");
  return seeds;
}

std::pair<int, int> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t used_k = 0;
      std::size_t used_n = 0;
      const int k = std::stoi(text.substr(0, slash), &used_k);
      const int n = std::stoi(text.substr(slash + 1), &used_n);
      if (used_k == slash && used_n == text.size() - slash - 1 && n >= 1 && k >= 1 && k <= n) return {k, n};
    }
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("bad shard '" + text + "': expected K/N with 1 <= K <= N");
}

std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs) {
  std::set<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::size_t found = 0;
      for (const auto& entry : fs::directory_iterator(in))
        if (entry.is_regular_file() &&
            (entry.path().extension() == ".yaml" || entry.path().extension() == ".yml")) {
          files.insert(entry.path().lexically_normal().string());
          ++found;
        }
      if (found == 0) throw std::invalid_argument("input folder '" + in + "' holds no .yaml scenario");
      continue;
    }
    if (fs::is_regular_file(in, ec)) {
      files.insert(fs::path(in).lexically_normal().string());
      continue;
    }
    glob_t g{};
    const int rc = ::glob(in.c_str(), 0, nullptr, &g);
    if (rc != 0 || g.gl_pathc == 0) {
      ::globfree(&g);
      throw std::invalid_argument("input '" + in + "' is no file or folder and matches nothing");
    }
    for (std::size_t i = 0; i < g.gl_pathc; ++i)
      files.insert(fs::path(g.gl_pathv[i]).lexically_normal().string());
    ::globfree(&g);
  }
  return {files.begin(), files.end()};
}

const std::vector<std::string>& batch_csv_columns() {
  static const std::vector<std::string> cols{"scenario",
                                             "seed",
                                             "config",
                                             "status",
                                             "sum_of_costs",
                                             "makespan",
                                             "runtime_s",
                                             "high_level_expanded",
                                             "low_level_calls",
                                             "rrt_nodes",
                                             "lower_bound",
                                             "ratio",
                                             "first_sum_of_costs",
                                             "first_solution_time_s",
                                             "final_sum_of_costs",
                                             "final_solution_time_s",
                                             "solution",
                                             "algorithm",
                                             "settings",
                                             "agents",
                                             "planner"};
  return cols;
}

// Appends whole lines to the CSV: one write(2) per line on an O_APPEND
// descriptor is atomic with respect to other appenders, then fsync.
class BatchRecorder::Appender {
 public:
  explicit Appender(const std::string& path) : path_(path) {
    const bool fresh = is_stream(path) || !fs::exists(path) || fs::file_size(path) == 0;
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOCTTY | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw std::runtime_error("cannot open CSV '" + path +
                               "' for appending: " + std::generic_category().message(errno));
    if (fresh) append(batch_csv_columns());
  }
  ~Appender() {
    if (fd_ >= 0) ::close(fd_);
  }
  Appender(const Appender&) = delete;
  Appender& operator=(const Appender&) = delete;

  void append(const std::vector<std::string>& fields) {
    const std::string line = csv_line(fields);
    std::lock_guard<std::mutex> lock(mutex_);
    const ssize_t n = ::write(fd_, line.data(), line.size());
    if (n != static_cast<ssize_t>(line.size()))
      throw std::runtime_error("cannot append to CSV '" + path_ + "'");
    ::fsync(fd_);
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

BatchRecorder::BatchRecorder(std::string out_dir, const std::string& csv)
    : out_dir_(std::move(out_dir)), csv_(std::make_unique<Appender>(csv)) {}

BatchRecorder::~BatchRecorder() = default;

void BatchRecorder::record(const std::string& solution_name, const std::string& solution_yaml,
                           const std::vector<std::string>& row) {
  const fs::path pending = pending_path(out_dir_, solution_name);
  write_file_atomically(pending.string(), solution_yaml);
  csv_->append(row);
  fs::rename(pending, fs::path(out_dir_) / solution_name);
}

BatchPlan plan_batch(const BatchSpec& spec) {
  if (spec.seeds.empty()) throw std::invalid_argument("batch: no seeds");
  const std::vector<std::string> files = expand_inputs(spec.inputs);
  const std::vector<Config> configs = configs_of(spec);
  check_distinct_names(files, configs);
  // Before anything is made: a value that is not one of its setting's is refused here.
  std::map<std::string, RowKind> kinds;
  for (const Config& c : configs) kinds[c.name] = {algorithm_text(c.overrides), overrides_text(c.overrides)};
  // A flag the configuration's algorithm does not read fails every run alike: refused before any.
  for (const Config& c : configs) check_overrides_apply(c.overrides);
  make_out_dir(spec.out_dir);
  BatchPlan plan;
  plan.out_dir = spec.out_dir;
  plan.csv = spec.csv.empty() ? (fs::path(spec.out_dir) / "results.csv").string() : spec.csv;

  std::vector<BatchRun> mine;
  std::size_t k = 0;
  for (const std::string& f : files)
    for (const Config& c : configs)
      for (std::uint64_t seed : spec.seeds)
        if (static_cast<int>(k++ % static_cast<std::size_t>(spec.shard_count)) + 1 == spec.shard_index)
          mine.push_back({f, c.name, seed, c.overrides, solution_name(f, c.name, seed),
                          kinds[c.name].algorithm, kinds[c.name].settings});
  check_outputs_of(mine, plan.out_dir, plan.csv, files);
  plan.total = mine.size();

  const RecordedRuns done = recorded_runs(plan.csv, kinds);
  for (BatchRun& r : mine) {
    const auto it = done.find({r.scenario, r.config, r.seed});
    if (it == done.end()) {
      plan.todo.push_back(r);
      plan.shard.emplace_back(std::move(r), std::vector<std::string>());
      continue;
    }
    check_same_setup(plan.csv, r, it->second.setup, current_setup(r.scenario, r.overrides));
    // Recorded, but killed before its file was renamed into place.
    const fs::path path = fs::path(plan.out_dir) / r.solution;
    const fs::path pending = pending_path(plan.out_dir, r.solution);
    std::error_code ec;
    if (!fs::exists(path, ec) && fs::exists(pending, ec)) fs::rename(pending, path);
    plan.shard.emplace_back(std::move(r), it->second.fields);
  }
  check_no_overwrite(plan.todo, plan.out_dir, plan.csv);
  return plan;
}

BatchRowResult run_batch_row(const BatchRun& run, const TerminationCondition& stop) {
  BatchRowResult out;
  Solution& sol = out.solution;
  RunSetup setup;
  try {
    const auto t0 = TerminationCondition::Clock::now();  // the run's time limit covers reading
    const Scenario sc = load_scenario(run.scenario);
    SolverSettings settings = resolve_settings(sc, run.overrides);
    settings.high.seed = run.seed;
    settings.high.threads = 1;  // parallelism is across runs
    setup = setup_of(sc, settings);
    sol = solve_checked(sc, settings, stop, t0).result.solution;
  } catch (const InputError& e) {
    sol.status = Status::InvalidInput;
    sol.message = e.what();
  } catch (const std::invalid_argument& e) {
    sol.status = Status::InvalidInput;
    sol.message = run.scenario + ": " + e.what();
  }
  if (sol.status != Status::Cancelled) out.row = csv_row(run, sol, setup);
  return out;
}

std::vector<std::vector<std::string>> shard_rows(const BatchPlan& plan,
                                                 const std::vector<std::vector<std::string>>& made) {
  const std::size_t config_col = column_of("config");
  std::map<RunKey, const std::vector<std::string>*> by_run;
  for (const std::vector<std::string>& row : made)
    if (row.size() == batch_csv_columns().size())
      by_run[{row[0], row[config_col], std::stoull(row[1])}] = &row;
  std::vector<std::vector<std::string>> out;
  for (const auto& [run, recorded] : plan.shard) {
    if (!recorded.empty()) {
      out.push_back(recorded);
    } else if (const auto it = by_run.find({run.scenario, run.config, run.seed}); it != by_run.end()) {
      out.push_back(*it->second);
    }
  }
  return out;
}

BatchSummary run_batch(const BatchSpec& spec, const TerminationCondition& stop) {
  if (spec.jobs < 1) throw std::invalid_argument("batch: --jobs must be >= 1");
  const BatchPlan plan = plan_batch(spec);
  const std::vector<BatchRun>& todo = plan.todo;
  BatchSummary summary;
  summary.total = plan.total;
  summary.skipped = plan.total - todo.size();

  BatchRecorder recorder(plan.out_dir, plan.csv);
  Progress progress(todo.size(), spec.progress);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> recorded{0};
  std::atomic<std::size_t> invalid{0};
  std::mutex invalid_mutex;
  // (scenario, message), sorted: a reason once, though every configuration and seed meets it.
  std::set<std::pair<std::string, std::string>> invalid_reasons;
  std::mutex error_mutex;
  std::optional<std::string> worker_error;
  std::mutex rows_mutex;
  std::vector<std::vector<std::string>> made;

  auto run_one = [&](const BatchRun& run) {
    BatchRowResult r = run_batch_row(run, stop);
    const Solution& sol = r.solution;
    if (sol.status == Status::InvalidInput) {
      ++invalid;
      std::lock_guard<std::mutex> lock(invalid_mutex);
      invalid_reasons.emplace(run.scenario, sol.message);
    }
    if (sol.status == Status::Cancelled) return;  // in flight when interrupted: not recorded
    recorder.record(run.solution, solution_to_yaml(sol), r.row);
    {
      std::lock_guard<std::mutex> lock(rows_mutex);
      made.push_back(std::move(r.row));
    }
    ++recorded;
    progress.done(sol.status == Status::Solved);
  };

  auto worker = [&]() {
    while (!stop.should_stop()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      try {
        run_one(todo[k]);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!worker_error) worker_error = run_label(todo[k]) + ": " + e.what();
        return;
      }
    }
  };
  const int n_threads =
      std::max(1, std::min<int>(spec.jobs, static_cast<int>(std::max<std::size_t>(todo.size(), 1))));
  std::vector<std::thread> threads;
  for (int t = 0; t < n_threads; ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (worker_error) throw std::runtime_error("batch: " + *worker_error);

  summary.run = recorded.load();
  summary.solved = progress.solved();
  summary.invalid = invalid.load();
  for (const auto& [scenario, reason] : invalid_reasons) summary.invalid_reasons.push_back(reason);
  summary.rows = shard_rows(plan, made);
  summary.interrupted = stop.should_stop() && summary.run + summary.skipped < summary.total;
  return summary;
}

}  // namespace cecbs::tools
