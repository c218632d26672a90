#pragma once
// Continuous-CBS's grid instances (`cecbs import`) (Andreychuk et
// al., "Multi-Agent Pathfinding with Continuous Time", IJCAI 2019; the
// instances of its repository) as a GridInstance (formats/grid_instance.hpp).
// tinyxml2 reads the XML; it is a private dependency of cecbs_formats.
//
// map.xml:                                   task.xml:
//   <root><map>                                <root>
//     <width>W</width> <height>H</height>        <agent start_i="4" start_j="8" goal_i="8" goal_j="1"/>
//     <grid width="W" height="H">                ... one agent per element (an `id` attribute is ignored)
//       <row>0 0 1 ...</row>   (H rows)        </root>
//     </grid>
//   </map></root>
// A row holds W cells, 0 free and 1 blocked, separated by white space or
// written together ("0010..."). W and H are given as <width>/<height> in <map>,
// as attributes of <grid>, or both (then equal). Cell (i, j) is row i (0 = the
// first <row>), column j: CCBS's i is the MovingAI y and j its x, so the cell
// is file-frame cell (x = j, y = i) and becomes the square
// [j*C, (j+1)*C] x [(H-1-i)*C, (H-i)*C] of the scenario (y up; movingai.hpp).
// CCBS puts its agents at cell centres, as the import does.

#include <string>

#include "cecbs/formats/grid_instance.hpp"

namespace cecbs {

// The map alone (no tasks). Throws InputError naming the file, line and field
// (element or attribute) on: XML syntax errors; a GraphML roadmap (CCBS's
// other map kind, refused by name); a missing <root>, <map> or <grid>; a size
// that is missing, not a positive integer, contradicted or above
// kMaxGridCells; a row with other than W cells or a cell other than 0 or 1;
// other than H rows.
GridMap parse_ccbs_map(const std::string& xml_text, const std::string& source_name);

// The tasks for `grid`, in file order, at their lines. Throws InputError on:
// XML syntax errors; a missing <root>; a child other than <agent>; a missing
// start_i, start_j, goal_i or goal_j (start_id / goal_id, CCBS's roadmap
// vertices, are refused by name); a value that is not a non-negative integer
// or lies outside the grid; a start or goal on a blocked cell; more than
// limits::kMaxAgents agents.
ScenFile parse_ccbs_task(const std::string& xml_text, const std::string& source_name, const GridMap& grid);

}  // namespace cecbs
