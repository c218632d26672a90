#pragma once
// The figures of a batch per configuration, from its CSV rows (batch.hpp):
// what `cecbs batch` prints at its end and `cecbs batch --summary CSV` prints again.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cecbs::tools {

struct ConfigSummary {
  std::string config;
  std::size_t runs = 0;    // rows
  std::size_t solved = 0;  // rows with status `solved`
  // Over every row, whatever its status: the time the runs took, in seconds.
  std::optional<double> median_runtime_s;
  std::optional<double> max_runtime_s;
  // Over the `solved` rows with a ratio: sum_of_costs / lower_bound.
  std::optional<double> median_ratio;
  // The rows of every other status (`solved_on_grid` among them: its bodies
  // may overlap), by status.
  std::map<std::string, std::size_t> failures;
};

// One summary per configuration, in the order each first appears. `rows` are
// CSV rows without the header, whose fields are named by `columns`; columns
// status, runtime_s and ratio are needed, config is `default` where absent.
// Throws std::invalid_argument naming a missing column or a field that is not a number.
std::vector<ConfigSummary> summarize_rows(const std::vector<std::string>& columns,
                                          const std::vector<std::vector<std::string>>& rows);

// summarize_rows of a CSV file (a last line without its newline, cut short by a
// kill, is left out). Throws std::invalid_argument naming the file when it
// cannot be read, is empty or lacks a column.
std::vector<ConfigSummary> summarize_csv(const std::string& path);

// One line per configuration under a header: config, solved (as solved/runs),
// median runtime [s], max runtime [s], median SoC/LB, failures ("timeout 2,
// failed 1"); an unknown figure is "-". Plain text in aligned columns, or a
// Markdown table. Runtimes with 3 decimals, ratios with 4.
std::string summary_table(const std::vector<ConfigSummary>& summaries, bool markdown);

}  // namespace cecbs::tools
