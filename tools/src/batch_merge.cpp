#include "cecbs/tools/batch_merge.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "cecbs/formats/atomic_write.hpp"
#include "csv.hpp"
#include "output_check.hpp"

namespace cecbs::tools {

namespace {

// Where a row was read, for messages: "'b.csv' line 4".
struct RowPlace {
  std::string file;
  std::size_t line = 0;
};

std::string place_text(const RowPlace& p) {
  return "'" + p.file + "' line " + std::to_string(p.line);
}

struct MergedRow {
  std::vector<std::string> fields;
  RowPlace place;
};

// (scenario, config, seed): the batch's order of runs (batch.hpp), with the
// configurations by name.
using RunKey = std::tuple<std::string, std::string, std::uint64_t>;

std::optional<std::size_t> index_of(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header.begin());
}

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read the CSV '" + path + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The columns that name a row's run in one header.
struct KeyColumns {
  std::size_t scenario = 0;
  std::optional<std::size_t> config;
  std::size_t seed = 0;
};

KeyColumns key_columns(const std::vector<std::string>& header, const std::string& path) {
  const auto scenario = index_of(header, "scenario");
  const auto seed = index_of(header, "seed");
  if (!scenario || !seed)
    throw std::invalid_argument("the CSV '" + path + "' has no column " + (scenario ? "seed" : "scenario") +
                                ": it is no batch CSV");
  return {*scenario, index_of(header, "config"), *seed};
}

RunKey key_of(const std::vector<std::string>& fields, const KeyColumns& cols, const RowPlace& place) {
  const std::string& seed_text = fields[cols.seed];
  std::uint64_t seed = 0;
  const char* end = seed_text.data() + seed_text.size();
  const auto [ptr, ec] = std::from_chars(seed_text.data(), end, seed);
  if (seed_text.empty() || ec != std::errc() || ptr != end)
    throw std::invalid_argument(place_text(place) + ": seed '" + seed_text + "' is not a whole number");
  return {fields[cols.scenario], cols.config ? fields[*cols.config] : "default", seed};
}

std::string run_text(const RunKey& key) {
  return "'" + std::get<0>(key) + "' config " + std::get<1>(key) + " seed " +
         std::to_string(std::get<2>(key));
}

}  // namespace

std::size_t merge_batch_csvs(const std::vector<std::string>& inputs, const std::string& out) {
  if (inputs.empty()) throw std::invalid_argument("no CSVs to merge");
  std::vector<NamedPath> sources;
  for (const std::string& in : inputs) sources.push_back({"an input", in});
  check_outputs({{"--merge", out}}, sources);

  std::optional<std::vector<std::string>> header;
  std::string header_file;
  std::string header_line;
  std::optional<KeyColumns> cols;
  std::map<RunKey, MergedRow> rows;
  for (const std::string& path : inputs) {
    const std::string text = read_whole(path);
    if (text.empty()) throw std::invalid_argument("the CSV '" + path + "' is empty: it has no header");
    if (text.back() != '\n')
      throw std::invalid_argument("the last line of the CSV '" + path +
                                  "' has no newline (its batch was killed while writing it): resume that "
                                  "batch, which drops it, then merge");
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);
    const std::vector<std::string> columns = parse_csv_line(line);
    if (!header) {
      cols = key_columns(columns, path);
      header = columns;
      header_file = path;
      header_line = line;
    } else if (columns != *header) {
      throw std::invalid_argument("the CSV '" + path + "' has other columns than '" + header_file +
                                  "' (header: " + line + "; '" + header_file + "': " + header_line +
                                  "): merge only CSVs of one batch");
    }
    for (std::size_t n = 2; std::getline(lines, line); ++n) {
      const RowPlace place{path, n};
      std::vector<std::string> fields = parse_csv_line(line);
      if (fields.size() != header->size())
        throw std::invalid_argument(place_text(place) + " has " + std::to_string(fields.size()) +
                                    " fields, the header " + std::to_string(header->size()));
      const RunKey key = key_of(fields, *cols, place);
      const auto [it, fresh] = rows.emplace(key, MergedRow{fields, place});
      if (!fresh && it->second.fields != fields)
        throw std::invalid_argument("two different rows of the run " + run_text(key) + ": " +
                                    place_text(it->second.place) + " and " + place_text(place) +
                                    "; keep one of them, then merge");
    }
  }
  std::string merged = csv_line(*header);
  for (const auto& [key, row] : rows) merged += csv_line(row.fields);
  write_file_atomically(out, merged);
  return rows.size();
}

}  // namespace cecbs::tools
