// Continuous-CBS grid maps and tasks (ccbs_reader.hpp), read with tinyxml2.

#include "cecbs/formats/ccbs_reader.hpp"

#include <tinyxml2.h>

#include <charconv>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"

namespace cecbs {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

class XmlSource {
 public:
  explicit XmlSource(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& field, const std::string& message) const {
    throw InputError({source_, line, 0}, field, message);
  }
  [[noreturn]] void fail(const XMLElement* at, const std::string& field, const std::string& message) const {
    fail(at ? at->GetLineNum() : 0, field, message);
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

void parse_document(XMLDocument& doc, const std::string& text, const XmlSource& src) {
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    src.fail(doc.ErrorLineNum(), "xml", std::string("not well-formed XML: ") + doc.ErrorName());
}

std::string quoted(const char* text) {
  return text ? "'" + std::string(text) + "'" : "nothing";
}

// A whole decimal number >= 0 that fits an int, with surrounding white space allowed.
std::optional<int> parse_count(const char* text) {
  if (!text) return std::nullopt;
  std::string_view s(text);
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return std::nullopt;
  s = s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
  int value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size() || value < 0) return std::nullopt;
  return value;
}

int read_size(const XmlSource& src, const XMLElement* at, const std::string& field, const char* text) {
  const std::optional<int> v = parse_count(text);
  if (!v || *v < 1) src.fail(at, field, "expected a positive integer, got " + quoted(text));
  return *v;
}

// W or H from <map><width> and <grid width="">: either, or both when they agree.
int grid_side(const XmlSource& src, const XMLElement* map, const XMLElement* grid, const char* name) {
  std::optional<int> side;
  if (const XMLElement* e = map->FirstChildElement(name))
    side = read_size(src, e, std::string("map.") + name, e->GetText());
  if (const char* attr = grid->Attribute(name)) {
    const std::string field = std::string("grid.") + name;
    const int v = read_size(src, grid, field, attr);
    if (side && *side != v)
      src.fail(grid, field,
               std::to_string(v) + " contradicts <" + name + ">" + std::to_string(*side) + "</" + name + ">");
    side = v;
  }
  if (!side)
    src.fail(map, std::string("map.") + name,
             std::string("missing: give <") + name + "> in <map> or the attribute " + name + " of <grid>");
  return *side;
}

// One <row>: W cells of 0 and 1, as words or as one word of W digits.
std::string read_row(const XmlSource& src, const XMLElement* row, int i, int width) {
  const std::string field = "row i=" + std::to_string(i);
  std::vector<std::string> words;
  std::istringstream in(row->GetText() ? row->GetText() : "");
  for (std::string w; in >> w;) words.push_back(w);
  if (words.size() == 1 && words[0].size() > 1) {
    std::string digits = words[0];
    words.clear();
    for (char c : digits) words.emplace_back(1, c);
  }
  if (static_cast<int>(words.size()) != width)
    src.fail(row, field,
             "the row has " + std::to_string(words.size()) + " cells, the map is " + std::to_string(width) +
                 " wide");
  std::string terrain(static_cast<std::size_t>(width), '.');
  for (std::size_t j = 0; j < words.size(); ++j) {
    if (words[j] != "0" && words[j] != "1")
      src.fail(row, field + " j=" + std::to_string(j),
               "expected 0 (free) or 1 (blocked), got '" + words[j] + "'");
    if (words[j] == "1") terrain[j] = '@';
  }
  return terrain;
}

const XMLElement* require_root(const XMLDocument& doc, const XmlSource& src) {
  const XMLElement* root = doc.RootElement();
  if (root && std::strcmp(root->Name(), "graphml") == 0)
    src.fail(root, "graphml",
             "a CCBS roadmap (GraphML) is not a grid; cecbs import reads CCBS grid maps (<root><map><grid>)");
  if (!root || std::strcmp(root->Name(), "root") != 0)
    src.fail(root, "root", "expected the element <root>, got " + quoted(root ? root->Name() : nullptr));
  return root;
}

// An attribute that is a cell index below `size` (the number of rows or columns).
int read_index(const XmlSource& src, const XMLElement* agent, const std::string& field, const char* name,
               int size, const char* what) {
  const char* text = agent->Attribute(name);
  if (!text) {
    const bool roadmap = agent->Attribute("start_id") || agent->Attribute("goal_id");
    src.fail(agent, field + "." + name,
             std::string("missing") +
                 (roadmap ? " (start_id and goal_id name roadmap vertices; a grid task gives start_i, "
                            "start_j, goal_i and goal_j)"
                          : ""));
  }
  const std::optional<int> v = parse_count(text);
  if (!v) src.fail(agent, field + "." + name, "expected a non-negative integer, got " + quoted(text));
  if (*v >= size)
    src.fail(agent, field + "." + name,
             std::to_string(*v) + " is outside the map's " + std::to_string(size) + " " + what);
  return *v;
}

}  // namespace

GridMap parse_ccbs_map(const std::string& xml_text, const std::string& source_name) {
  const XmlSource src(source_name);
  XMLDocument doc;
  parse_document(doc, xml_text, src);
  const XMLElement* root = require_root(doc, src);
  const XMLElement* map = root->FirstChildElement("map");
  if (!map) src.fail(root, "map", "missing: the element <map> in <root>");
  const XMLElement* grid_node = map->FirstChildElement("grid");
  if (!grid_node) src.fail(map, "grid", "missing: the element <grid> in <map>");
  GridMap grid;
  grid.source = source_name;
  grid.width = grid_side(src, map, grid_node, "width");
  grid.height = grid_side(src, map, grid_node, "height");
  if (static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height) > kMaxGridCells)
    src.fail(grid_node, "grid",
             "a grid of " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                 " cells is more than the limit of " + std::to_string(kMaxGridCells) + " cells");
  int i = 0;
  for (const XMLElement* row = grid_node->FirstChildElement(); row; row = row->NextSiblingElement(), ++i) {
    if (std::strcmp(row->Name(), "row") != 0)
      src.fail(row, "grid", "expected only <row> elements in <grid>, got <" + std::string(row->Name()) + ">");
    if (i >= grid.height)
      src.fail(row, "grid", "more rows than the map's height " + std::to_string(grid.height));
    grid.rows.push_back(read_row(src, row, i, grid.width));
  }
  if (i != grid.height)
    src.fail(
        grid_node, "grid",
        "the grid has " + std::to_string(i) + " rows, the map's height is " + std::to_string(grid.height));
  return grid;
}

ScenFile parse_ccbs_task(const std::string& xml_text, const std::string& source_name, const GridMap& grid) {
  const XmlSource src(source_name);
  XMLDocument doc;
  parse_document(doc, xml_text, src);
  const XMLElement* root = require_root(doc, src);
  ScenFile out;
  out.source = source_name;
  for (const XMLElement* agent = root->FirstChildElement(); agent; agent = agent->NextSiblingElement()) {
    const std::string field = "agent[" + std::to_string(out.entries.size()) + "]";
    if (std::strcmp(agent->Name(), "agent") != 0)
      src.fail(agent, field,
               "expected only <agent> elements in <root>, got <" + std::string(agent->Name()) + ">");
    if (out.entries.size() >= limits::kMaxAgents)
      src.fail(agent, field, "more agents than the limit of " + std::to_string(limits::kMaxAgents));
    ScenEntry e;
    e.map = grid.source;
    e.map_width = grid.width;
    e.map_height = grid.height;
    e.start_y = read_index(src, agent, field, "start_i", grid.height, "rows");
    e.start_x = read_index(src, agent, field, "start_j", grid.width, "columns");
    e.goal_y = read_index(src, agent, field, "goal_i", grid.height, "rows");
    e.goal_x = read_index(src, agent, field, "goal_j", grid.width, "columns");
    // Said in CCBS's own (i, j), before the import would say it in MovingAI's (x, y).
    for (const auto& [what, i, j] :
         {std::tuple{"start", e.start_y, e.start_x}, std::tuple{"goal", e.goal_y, e.goal_x}})
      if (grid.terrain(j, i) == '@')
        src.fail(agent, field + "." + what,
                 "cell (i=" + std::to_string(i) + ", j=" + std::to_string(j) + ") is blocked (1 in the map)");
    e.line = agent->GetLineNum();
    out.entries.push_back(e);
  }
  return out;
}

}  // namespace cecbs
