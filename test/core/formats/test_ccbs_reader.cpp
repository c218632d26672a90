// Continuous-CBS grid maps and tasks (ccbs_reader.hpp): both row forms, the
// (i, j) convention, and the errors for malformed files.
#include <catch2/catch.hpp>

#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/ccbs_reader.hpp"

using namespace cecbs;

namespace {

std::string map_xml(const std::string& size, const std::string& rows) {
  return "<?xml version=\"1.0\" ?>\n<root>\n<map>\n" + size + "<grid>\n" + rows +
         "</grid>\n</map>\n</root>\n";
}

template <class Read>
std::string error_of(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("accepted");
  return "";
}

const std::string kSize = "<width>3</width><height>2</height>\n";

}  // namespace

// row i=0: 0 1 0    ->  file frame rows[0] = ".@."
// row i=1: 0 0 1    ->             rows[1] = "..@"
TEST_CASE("CCBS map: spaced and compact rows, size from <map> or <grid>", "[ccbs]") {
  const GridMap spaced = parse_ccbs_map(map_xml(kSize, "<row>0 1 0</row>\n<row>0 0 1</row>\n"), "m.xml");
  CHECK(spaced.width == 3);
  CHECK(spaced.height == 2);
  CHECK(spaced.rows == std::vector<std::string>{".@.", "..@"});
  const std::string compact =
      "<?xml version=\"1.0\" ?>\n<root><map><grid width=\"3\" height=\"2\">\n"
      "<row>010</row>\n<row>001</row>\n</grid></map></root>\n";
  CHECK(parse_ccbs_map(compact, "m.xml").rows == spaced.rows);
}

TEST_CASE("CCBS task: i is the row, j the column", "[ccbs]") {
  const GridMap grid = parse_ccbs_map(map_xml(kSize, "<row>0 1 0</row>\n<row>0 0 1</row>\n"), "m.xml");
  const ScenFile tasks = parse_ccbs_task(
      "<root>\n  <agent id=\"0\" start_i=\"1\" start_j=\"0\" goal_i=\"0\" goal_j=\"2\"/>\n</root>\n", "t.xml",
      grid);
  REQUIRE(tasks.entries.size() == 1);
  CHECK(tasks.entries[0].start_x == 0);
  CHECK(tasks.entries[0].start_y == 1);
  CHECK(tasks.entries[0].goal_x == 2);
  CHECK(tasks.entries[0].goal_y == 0);
  CHECK(tasks.entries[0].line == 2);
}

TEST_CASE("CCBS: malformed maps and tasks name file, line and field", "[ccbs][reject]") {
  const auto map_error = [](const std::string& xml) {
    return error_of([&] { parse_ccbs_map(xml, "m.xml"); });
  };
  CHECK(map_error(map_xml(kSize, "<row>0 1 0</row>\n<row>0 0</row>\n")) ==
        "m.xml:7: row i=1: the row has 2 cells, the map is 3 wide");
  CHECK(map_error(map_xml(kSize, "<row>0 1 0</row>\n<row>0 2 1</row>\n")) ==
        "m.xml:7: row i=1 j=1: expected 0 (free) or 1 (blocked), got '2'");
  CHECK(map_error(map_xml(kSize, "<row>0 1 0</row>\n")) ==
        "m.xml:5: grid: the grid has 1 rows, the map's height is 2");
  CHECK(map_error(map_xml("<width>3</width>\n", "<row>0 1 0</row>\n")) ==
        "m.xml:3: map.height: missing: give <height> in <map> or the attribute height of <grid>");
  CHECK(map_error(map_xml("<width>x</width><height>1</height>\n", "<row>0 1 0</row>\n")) ==
        "m.xml:4: map.width: expected a positive integer, got 'x'");
  CHECK(map_error("<root><map><width>3</width><height>1</height><grid width=\"4\"><row>0 0 "
                  "0</row></grid></map></root>") == "m.xml:1: grid.width: 4 contradicts <width>3</width>");
  CHECK(map_error("<root><map><grid>").rfind("m.xml:1: xml: not well-formed XML: ", 0) == 0);
  CHECK(map_error("<graphml><graph/></graphml>") ==
        "m.xml:1: graphml: a CCBS roadmap (GraphML) is not a grid; cecbs import reads CCBS grid maps "
        "(<root><map><grid>)");

  const GridMap grid = parse_ccbs_map(map_xml(kSize, "<row>0 1 0</row>\n<row>0 0 1</row>\n"), "m.xml");
  const auto task_error = [&](const std::string& xml) {
    return error_of([&] { parse_ccbs_task(xml, "t.xml", grid); });
  };
  CHECK(task_error("<root>\n<agent start_i=\"2\" start_j=\"0\" goal_i=\"0\" goal_j=\"0\"/>\n</root>") ==
        "t.xml:2: agent[0].start_i: 2 is outside the map's 2 rows");
  CHECK(task_error("<root>\n<agent start_i=\"0\" start_j=\"-1\" goal_i=\"0\" goal_j=\"0\"/>\n</root>") ==
        "t.xml:2: agent[0].start_j: expected a non-negative integer, got '-1'");
  CHECK(task_error("<root>\n<agent start_id=\"0\" goal_id=\"1\"/>\n</root>") ==
        "t.xml:2: agent[0].start_i: missing (start_id and goal_id name roadmap vertices; a grid task gives "
        "start_i, start_j, goal_i and goal_j)");
  CHECK(task_error("<root>\n<agent start_i=\"0\" start_j=\"0\" goal_i=\"1\" goal_j=\"2\"/>\n</root>") ==
        "t.xml:2: agent[0].goal: cell (i=1, j=2) is blocked (1 in the map)");
  CHECK(task_error("<root>\n<task/>\n</root>") ==
        "t.xml:2: agent[0]: expected only <agent> elements in <root>, got <task>");
}
