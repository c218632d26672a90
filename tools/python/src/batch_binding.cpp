// The parts of cecbs.batch (cecbs/batch.py) that are the CLI's batch
// (tools/batch.hpp): the plan with every check before any run, one run as
// plain data (a dict an executor can pickle to another process or machine)
// to a CSV row and solution text, the recorder of rows and solutions, the
// summary per configuration and the merge of shard CSVs.

#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "cecbs/tools/batch.hpp"
#include "cecbs/tools/batch_merge.hpp"
#include "cecbs/tools/batch_summary.hpp"

namespace cecbs::python {

namespace {

// Keywords as a batch's overrides, read as cecbs.solve reads them (yaml_text:
// a string stays a string); None leaves a setting alone. A setting the batch
// chooses per run (seed: the seeds; threads: one a run; keep_tree) is refused
// as the CLI refuses its flag.
tools::SettingOverrides overrides_from(const py::dict& settings, const std::string& where) {
  tools::SettingOverrides o;
  for (const auto& [k, value] : settings) {
    const std::string key = py::str(k);
    if (value.is_none()) continue;
    const SettingInfo* info = find_setting(key);
    if (info && info->per_run)
      throw std::invalid_argument(where + "'" + key +
                                  "' is chosen per run by the batch (seeds=; one thread a run; no trees), "
                                  "not by a setting");
    try {
      o.set(key, yaml_text(value, key));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + e.what());
    }
  }
  return o;
}

py::dict item_of(const tools::BatchRun& run) {
  py::list overrides;
  for (const SettingOverride& e : run.overrides.entries())
    overrides.append(py::make_tuple(e.key, e.text, e.origin));
  py::dict item;
  item["scenario"] = run.scenario;
  item["config"] = run.config;
  item["seed"] = run.seed;
  item["overrides"] = overrides;
  item["solution"] = run.solution;
  item["algorithm"] = run.algorithm;
  item["settings"] = run.settings;
  return item;
}

tools::BatchRun run_of(const py::dict& item) {
  tools::BatchRun run;
  run.scenario = item["scenario"].cast<std::string>();
  run.config = item["config"].cast<std::string>();
  run.seed = item["seed"].cast<std::uint64_t>();
  for (const py::handle e : item["overrides"]) {
    const auto [key, text, origin] = e.cast<std::tuple<std::string, std::string, std::string>>();
    run.overrides.set(key, text, origin);
  }
  run.solution = item["solution"].cast<std::string>();
  run.algorithm = item["algorithm"].cast<std::string>();
  run.settings = item["settings"].cast<std::string>();
  return run;
}

tools::BatchPlan plan(const std::vector<std::string>& scenarios, const std::vector<std::uint64_t>& seeds,
                      const std::string& output, const std::string& csv, const py::dict& settings,
                      const std::optional<std::vector<std::pair<std::string, py::dict>>>& configs,
                      int shard_index, int shard_count) {
  tools::BatchSpec spec;
  spec.inputs = scenarios;
  spec.seeds = seeds;
  spec.out_dir = output;
  spec.csv = csv;
  spec.shard_index = shard_index;
  spec.shard_count = shard_count;
  spec.overrides = overrides_from(settings, "batch: ");
  if (configs)
    for (const auto& [name, config_settings] : *configs)
      spec.configs.push_back({name, overrides_from(config_settings, "configuration '" + name + "': ")});
  return tools::plan_batch(spec);
}

// One run, its row and its solution's text; the GIL released, Ctrl-C raises
// KeyboardInterrupt (the run is then not recorded).
py::dict run_row(const py::dict& item) {
  const tools::BatchRun run = run_of(item);
  tools::BatchRowResult result;
  std::string yaml;
  run_interruptible([&](const TerminationCondition& stop) {
    result = tools::run_batch_row(run, stop);
    if (!result.row.empty()) yaml = solution_to_yaml(result.solution);
  });
  py::dict out;
  out["status"] = std::string(to_string(result.solution.status));
  out["message"] = result.solution.message;
  out["row"] = result.row.empty() ? py::object(py::none()) : py::cast(result.row);
  out["solution"] = yaml;
  return out;
}

}  // namespace

void bind_batch(py::module_& m) {
  py::class_<tools::BatchPlan>(m, "_BatchPlan")
      .def_readonly("out_dir", &tools::BatchPlan::out_dir)
      .def_readonly("csv", &tools::BatchPlan::csv)
      .def_readonly("total", &tools::BatchPlan::total)
      .def_property_readonly("todo",
                             [](const tools::BatchPlan& p) {
                               py::list items;
                               for (const tools::BatchRun& r : p.todo) items.append(item_of(r));
                               return items;
                             })
      .def("rows", &tools::shard_rows, py::arg("made"),
           "The rows of the shard's runs in the batch's order: recorded ones, then `made` ones.");
  m.def("_batch_plan", &plan, py::arg("scenarios"), py::arg("seeds"), py::arg("output"), py::arg("csv"),
        py::arg("settings"), py::arg("configs"), py::arg("shard_index"), py::arg("shard_count"));
  m.def("_batch_run_row", &run_row, py::arg("item"));
  py::class_<tools::BatchRecorder>(m, "_BatchRecorder")
      .def(py::init<std::string, const std::string&>(), py::arg("out_dir"), py::arg("csv"))
      .def("record", &tools::BatchRecorder::record, py::arg("solution_name"), py::arg("solution_yaml"),
           py::arg("row"), py::call_guard<py::gil_scoped_release>());

  py::class_<tools::ConfigSummary>(m, "ConfigSummary",
                                   "The figures of one configuration of a batch (cecbs batch --summary).")
      .def_readonly("config", &tools::ConfigSummary::config)
      .def_readonly("runs", &tools::ConfigSummary::runs)
      .def_readonly("solved", &tools::ConfigSummary::solved)
      .def_readonly("median_runtime_s", &tools::ConfigSummary::median_runtime_s)
      .def_readonly("max_runtime_s", &tools::ConfigSummary::max_runtime_s)
      .def_readonly("median_ratio", &tools::ConfigSummary::median_ratio)
      .def_readonly("failures", &tools::ConfigSummary::failures)
      .def("__repr__", [](const tools::ConfigSummary& s) {
        return "<ConfigSummary " + s.config + ": " + std::to_string(s.solved) + "/" + std::to_string(s.runs) +
               " solved>";
      });
  m.def("batch_csv_columns", &tools::batch_csv_columns, "The columns of a batch CSV, in order.");
  m.def("parse_seeds", &tools::parse_seeds, py::arg("text"),
        "\"1..10\", \"3\", \"1,2,7\" -> a list of seeds.");
  m.def("parse_shard", &tools::parse_shard, py::arg("text"), "\"K/N\" -> (K, N).");
  m.def("summarize_rows", &tools::summarize_rows, py::arg("columns"), py::arg("rows"),
        "One ConfigSummary per configuration of batch CSV rows (lists of fields named by columns).");
  m.def(
      "summarize_csv",
      [](const std::string& path) {
        require_existing_file(path);
        return tools::summarize_csv(path);
      },
      py::arg("path"), "One ConfigSummary per configuration of a batch CSV (cecbs batch --summary).");
  m.def("summary_table", &tools::summary_table, py::arg("summaries"), py::arg("markdown") = false,
        "The table `cecbs batch --summary` prints (a Markdown table with markdown=True).");
  m.def(
      "merge_csvs",
      [](const std::vector<std::string>& inputs, const std::string& out) {
        for (const std::string& in : inputs) require_existing_file(in);
        return tools::merge_batch_csvs(inputs, out);
      },
      py::arg("inputs"), py::arg("out"),
      "cecbs batch --merge OUT INPUTS...: the shards' CSVs joined into `out`, each run once, in the\n"
      "batch's order; returns the number of rows. ValueError naming the file and line for CSVs of\n"
      "other columns, or two different rows of one run.");
}

}  // namespace cecbs::python
