#include "cecbs/tools/batch_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "csv.hpp"

namespace cecbs::tools {

namespace {

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
}

std::string fixed(const std::optional<double>& v, int decimals) {
  if (!v) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, *v);
  return text;
}

double number(const std::string& text, const std::string& column, std::size_t row) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("row " + std::to_string(row) + ": " + column + " '" + text +
                              "' is not a number");
}

std::vector<std::string> cells_of(const ConfigSummary& s) {
  std::string failures;
  for (const auto& [status, n] : s.failures)
    failures += (failures.empty() ? "" : ", ") + status + " " + std::to_string(n);
  return {s.config,
          std::to_string(s.solved) + "/" + std::to_string(s.runs),
          fixed(s.median_runtime_s, 3),
          fixed(s.max_runtime_s, 3),
          fixed(s.median_ratio, 4),
          failures.empty() ? "-" : failures};
}

}  // namespace

std::vector<ConfigSummary> summarize_rows(const std::vector<std::string>& columns,
                                          const std::vector<std::vector<std::string>>& rows) {
  auto index = [&columns](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) return std::nullopt;
    return static_cast<std::size_t>(it - columns.begin());
  };
  auto needed = [&index](const std::string& name) {
    if (const auto at = index(name)) return *at;
    throw std::invalid_argument("no column " + name);
  };
  const std::size_t status_col = needed("status");
  const std::size_t runtime_col = needed("runtime_s");
  const std::size_t ratio_col = needed("ratio");
  const std::optional<std::size_t> config_col = index("config");

  std::vector<ConfigSummary> out;
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> values;  // runtimes, ratios
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::vector<std::string>& row = rows[r];
    if (row.size() != columns.size())
      throw std::invalid_argument("row " + std::to_string(r + 1) + " has " + std::to_string(row.size()) +
                                  " fields, the header " + std::to_string(columns.size()));
    const std::string config = config_col ? row[*config_col] : "default";
    auto it =
        std::find_if(out.begin(), out.end(), [&](const ConfigSummary& s) { return s.config == config; });
    if (it == out.end()) {
      ConfigSummary fresh;
      fresh.config = config;
      it = out.insert(out.end(), std::move(fresh));
    }
    auto& [runtimes, ratios] = values[config];
    ++it->runs;
    runtimes.push_back(number(row[runtime_col], "runtime_s", r + 1));
    if (row[status_col] == "solved") {
      ++it->solved;
      if (!row[ratio_col].empty()) ratios.push_back(number(row[ratio_col], "ratio", r + 1));
    } else {
      ++it->failures[row[status_col]];
    }
  }
  for (ConfigSummary& s : out) {
    const auto& [runtimes, ratios] = values[s.config];
    s.median_runtime_s = median(runtimes);
    s.max_runtime_s = *std::max_element(runtimes.begin(), runtimes.end());
    s.median_ratio = median(ratios);
  }
  return out;
}

std::vector<ConfigSummary> summarize_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read the CSV '" + path + "'");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.resize(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line)) throw std::invalid_argument("the CSV '" + path + "' has no header");
  const std::vector<std::string> columns = parse_csv_line(line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) rows.push_back(parse_csv_line(line));
  try {
    return summarize_rows(columns, rows);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("the CSV '" + path + "': " + e.what());
  }
}

std::string summary_table(const std::vector<ConfigSummary>& summaries, bool markdown) {
  std::vector<std::vector<std::string>> table{
      {"config", "solved", "median runtime [s]", "max runtime [s]", "median SoC/LB", "failures"}};
  for (const ConfigSummary& s : summaries) table.push_back(cells_of(s));
  std::ostringstream out;
  if (markdown) {
    for (std::size_t r = 0; r < table.size(); ++r) {
      for (const std::string& cell : table[r]) out << "| " << cell << ' ';
      out << "|\n";
      if (r == 0) out << "|---|---|---|---|---|---|\n";
    }
    return out.str();
  }
  std::vector<std::size_t> width(table[0].size(), 0);
  for (const auto& row : table)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : table) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c)
      line += c + 1 == row.size() ? row[c] : row[c] + std::string(width[c] - row[c].size() + 2, ' ');
    out << line << '\n';
  }
  return out.str();
}

}  // namespace cecbs::tools
