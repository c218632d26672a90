// MovingAI .map and .scen readers and the block cover of a grid (movingai.hpp).
// The conversion to scenarios is movingai_import.cpp.

#include "cecbs/formats/movingai.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "cecbs/core/errors.hpp"
#include "cecbs/free_space/cell_components.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace {

// The text split into lines (carriage returns at the ends dropped), numbered from 1.
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    pos = end + 1;
  }
  return lines;
}

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool parse_int(const std::string& word, int& out) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, out);
  return ec == std::errc() && ptr == end && out >= 0;
}

bool parse_double(const std::string& word, double& out) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out) && out >= 0.0;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

class LineReader {
 public:
  LineReader(const std::string& text, std::string source)
      : lines_(split_lines(text)), source_(std::move(source)) {}

  std::size_t size() const { return lines_.size(); }
  const std::string& line(std::size_t i) const { return lines_[i]; }
  SourceMark mark(std::size_t i, int column = 0) const { return {source_, static_cast<int>(i) + 1, column}; }
  [[noreturn]] void fail(std::size_t i, const std::string& field, const std::string& message,
                         int column = 0) const {
    throw InputError(mark(i, column), field, message);
  }

 private:
  std::vector<std::string> lines_;
  std::string source_;
};

// `key <positive integer>` on header line i.
int header_number(const LineReader& in, std::size_t i, const std::string& key) {
  const std::vector<std::string> w = split_words(in.line(i));
  int value = 0;
  if (w.size() != 2 || w[0] != key || !parse_int(w[1], value) || value <= 0)
    in.fail(i, key, "expected '" + key + " <positive integer>', got " + quoted(in.line(i)));
  return value;
}

void read_header(const LineReader& in, GridMap& grid) {
  if (in.size() < 4) in.fail(in.size(), "header", "the header needs 4 lines (type, height, width, map)");
  const std::vector<std::string> type = split_words(in.line(0));
  if (type.size() != 2 || type[0] != "type")
    in.fail(0, "type", "expected 'type octile', got " + quoted(in.line(0)));
  if (type[1] != "octile")
    in.fail(0, "type", "unsupported map type " + quoted(type[1]) + " (expected 'octile')");
  const bool height_first = split_words(in.line(1)).size() > 0 && split_words(in.line(1))[0] == "height";
  grid.height = header_number(in, height_first ? 1 : 2, "height");
  grid.width = header_number(in, height_first ? 2 : 1, "width");
  if (split_words(in.line(3)) != std::vector<std::string>{"map"})
    in.fail(3, "map", "expected 'map', got " + quoted(in.line(3)));
}

void check_row(const LineReader& in, std::size_t i, const GridMap& grid, int y) {
  const std::string& row = in.line(i);
  const std::string field = "row y=" + std::to_string(y);
  if (static_cast<int>(row.size()) != grid.width)
    in.fail(i, field,
            "the row has " + std::to_string(row.size()) + " characters, the header says width " +
                std::to_string(grid.width));
  for (std::size_t x = 0; x < row.size(); ++x) {
    try {
      terrain_blocked(row[x], false);
    } catch (const std::invalid_argument& e) {
      in.fail(i, field, e.what(), static_cast<int>(x) + 1);
    }
  }
}

bool blank(const std::string& line) {
  return line.find_first_not_of(" \t") == std::string::npos;
}

// No more rows: the text ends at line i or has only blank lines from there.
bool only_blank_from(const LineReader& in, std::size_t i) {
  for (; i < in.size(); ++i)
    if (!blank(in.line(i))) return false;
  return true;
}

ScenEntry read_entry(const LineReader& in, std::size_t i) {
  const std::vector<std::string> w = split_words(in.line(i));
  const std::string field = "entry";
  if (w.size() != 9)
    in.fail(i, field,
            "expected 9 fields (bucket, map, width, height, start_x, start_y, goal_x, goal_y, optimal "
            "length), got " +
                std::to_string(w.size()));
  ScenEntry e;
  e.map = w[1];
  e.line = static_cast<int>(i) + 1;
  const char* names[] = {"bucket", "", "width", "height", "start_x", "start_y", "goal_x", "goal_y"};
  int* targets[] = {&e.bucket,  nullptr,    &e.map_width, &e.map_height,
                    &e.start_x, &e.start_y, &e.goal_x,    &e.goal_y};
  for (std::size_t k = 0; k < 8; ++k)
    if (targets[k] && !parse_int(w[k], *targets[k]))
      in.fail(i, names[k], "expected a non-negative integer, got " + quoted(w[k]));
  if (!parse_double(w[8], e.optimal_length))
    in.fail(i, "optimal_length", "expected a finite number >= 0, got " + quoted(w[8]));
  return e;
}

}  // namespace

bool terrain_blocked(char c, bool sw_passable) {
  switch (c) {
    case '.':
    case 'G':
      return false;
    case '@':
    case 'O':
    case 'T':
      return true;
    case 'S':
    case 'W':
      return !sw_passable;
    default:
      break;
  }
  const bool printable = c >= ' ' && c <= '~';
  const std::string shown =
      printable ? quoted(std::string(1, c)) : "code " + std::to_string(static_cast<unsigned char>(c));
  throw std::invalid_argument("unknown terrain character " + shown + " (MovingAI maps use . G @ O T S W)");
}

GridMap parse_movingai_map(const std::string& text, const std::string& source_name) {
  const LineReader in(text, source_name);
  GridMap grid;
  grid.source = source_name;
  read_header(in, grid);
  std::size_t i = 4;
  for (int y = 0; y < grid.height; ++y, ++i) {
    if (only_blank_from(in, i))
      in.fail(i, "map",
              "the map has " + std::to_string(y) + " rows, the header says height " +
                  std::to_string(grid.height));
    check_row(in, i, grid, y);
    grid.rows.push_back(in.line(i));
  }
  for (; i < in.size(); ++i)
    if (!blank(in.line(i)))
      in.fail(i, "map", "more rows than the header's height " + std::to_string(grid.height));
  return grid;
}

GridMap load_movingai_map(const std::string& path) {
  return parse_movingai_map(yaml_io::read_text_file(path), path);
}

ScenFile parse_movingai_scen(const std::string& text, const std::string& source_name) {
  const LineReader in(text, source_name);
  ScenFile out;
  out.source = source_name;
  const std::vector<std::string> head = in.size() > 0 ? split_words(in.line(0)) : std::vector<std::string>{};
  double version = 0.0;
  if (head.size() != 2 || head[0] != "version" || !parse_double(head[1], version))
    in.fail(0, "version",
            "expected 'version <number>' on the first line, got " +
                quoted(in.size() > 0 ? in.line(0) : std::string()));
  for (std::size_t i = 1; i < in.size(); ++i)
    if (!blank(in.line(i))) out.entries.push_back(read_entry(in, i));
  return out;
}

ScenFile load_movingai_scen(const std::string& path) {
  return parse_movingai_scen(yaml_io::read_text_file(path), path);
}

std::vector<CellBlock> cover_blocked_cells(const GridMap& grid, bool sw_passable) {
  std::vector<CellBlock> blocks;
  // Blocks that end at the previous row, by x0 (runs of one row never overlap).
  std::vector<std::size_t> open;
  for (int y = 0; y < grid.height; ++y) {
    std::vector<std::size_t> next;
    std::size_t k = 0;  // walks `open`, whose x0 increase as the runs of this row do
    for (int x = 0; x < grid.width;) {
      if (!terrain_blocked(grid.terrain(x, y), sw_passable)) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < grid.width && terrain_blocked(grid.terrain(x, y), sw_passable)) ++x;
      while (k < open.size() && blocks[open[k]].x0 < x0) ++k;
      if (k < open.size() && blocks[open[k]].x0 == x0 && blocks[open[k]].x1 == x) {
        blocks[open[k]].y1 = y + 1;
        next.push_back(open[k]);
      } else {
        blocks.push_back({x0, y, x, y + 1});
        next.push_back(blocks.size() - 1);
      }
    }
    open = std::move(next);
  }
  return blocks;
}

std::vector<int> free_cell_components(const GridMap& grid, bool sw_passable) {
  const std::size_t w = static_cast<std::size_t>(grid.width);
  std::vector<std::uint8_t> blocked(w * static_cast<std::size_t>(grid.height));
  for (std::size_t c = 0; c < blocked.size(); ++c)
    blocked[c] = terrain_blocked(grid.rows[c / w][c % w], sw_passable) ? 1 : 0;
  return free_cell_labels(blocked, w);
}

Rect block_rect(const GridMap& grid, double cell, const CellBlock& b) {
  return {Vec2(b.x0 * cell, (grid.height - b.y1) * cell), Vec2(b.x1 * cell, (grid.height - b.y0) * cell)};
}

Vec2 cell_centre(const GridMap& grid, double cell, int x, int y) {
  return {(x + 0.5) * cell, (grid.height - y - 0.5) * cell};
}

}  // namespace cecbs
