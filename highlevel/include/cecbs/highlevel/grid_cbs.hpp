#pragma once
// Grid CBS, `algorithm: grid-cbs`: the discrete baseline of the CE-CBS paper's
// comparison. Standard Conflict-Based Search (Sharon,
// Stern, Felner, Sturtevant, "Conflict-based search for optimal multi-agent
// pathfinding", AIJ 2015) with space-time A* on an 8-connected grid made from the
// scenario.
//
// What the plan guarantees, honestly: it is conflict-free on the GRID TIMELINE, as
// points: on the common clock where every action (straight move, diagonal move,
// wait) takes one step, no two agents share a cell at a step (vertex conflict),
// swap cells along an edge in one step (edge conflict), or make the two crossing
// diagonal moves of one 2 x 2 block in one step (crossing conflict). For point
// agents moving at one step per action these three are exactly all collisions
// (two moves between lattice points meet mid-step only when their midpoints agree).
// Bodies are ignored by default, as in the paper's comparison; with `inflate` only
// the obstacles and bounds are inflated by each agent's radius, agent bodies are
// still not checked against each other. The written trajectories run at the
// agents' speeds (below), so their continuous timeline is not the grid clock.
// The independent validator may therefore report bodies in contact: agents with
// each other, and by default (bodies ignored) also with obstacles and the bounds;
// never a malformed schedule, a wrong start or goal, excess speed or a wrong cost.
// The centre paths never touch an obstacle; with `inflate` no body touches an
// obstacle or leaves the bounds.
//
// The grid (GridCbsMap): cells of side `cell` over the bounds, cell (i, j) covering
// [x0 + i c, x0 + (i+1) c] x [y0 + j c, y0 + (j+1) c], centre at ((i + 0.5) c + x0,
// (j + 0.5) c + y0); cols = floor(width / c + 1e-9) (the cells that fit; the 1e-9
// absorbs rounding, e.g. 540 / 0.1), likewise rows. A cell is blocked when a
// closed obstacle rectangle reaches into its open square. (Cells that an
// obstacle only touches along their border stay free: a grid-aligned obstacle
// [1, 3] x [1, 2] blocks exactly its two cells, not the ten around it, so the
// shipped 4 x 4 rooms and MovingAI imports keep their corridors.) A move is
// allowed when both cells are free, for a diagonal also both side cells (no corner
// cutting), and the segment between the two centres touches no obstacle
// (touching counts), so a centre path never touches an obstacle. With `inflate`
// and radius r, additionally for that agent: a cell is blocked when its centre is
// within r of an obstacle (distance <= r) or closer than r to a side of the
// bounds (distance < r; exactly r is in, as in check_scenario), and a move is
// allowed only if the segment stays farther than r from every obstacle; so the
// body along the centre path never touches an obstacle or leaves the bounds.
//
// Start and goal: each maps to the cell containing the point (a point on a border
// between cells belongs to the cell on its upper/right side, except on the far
// side of the grid). The written path is prefixed with the exact start point and
// suffixed with the exact goal point (skipped where the point is the centre), so
// the plan starts and ends exactly at them; the straight connection lies inside
// the cell. A start or goal outside the grid or in a blocked cell, two agents
// sharing a start (or goal) cell, or a goal cell not reachable from the start
// cell on the static grid make the result Infeasible with a message naming it.
//
// Costs. The CBS objective is the standard sum of costs on the grid: a straight
// move costs c, a diagonal move sqrt(2) c, a wait c (waiting costs like a straight
// move, as in standard CBS, so A* stays well defined and optimal); an agent's cost
// runs until it arrives at its goal for the last time. A* uses the octile
// distance, admissible and consistent for these moves. Costs are kept exactly as
// a c + b sqrt(2) c with integers a, b (GridCost), so equal costs tie exactly.
//
// Output. Each agent's cell path becomes a timed polyline: exact start, the cell
// centres, exact goal, traversed at the agent's speed (time = length / speed); a
// wait step becomes a pause of c / speed (two points at one position, increasing
// time). Solution::sum_of_costs is the sum of the polyline LENGTHS (what the
// validator measures; waits add no length, the start and goal connections do);
// the CBS objective is the counter `grid_cbs_objective` (grid moves and waits only).
//
// The pieces of the search (grid, costs, space-time A*, conflicts, the tree)
// are internal to cecbs_highlevel: highlevel/src/grid_cbs_internal.hpp.

#include "cecbs/highlevel/solve.hpp"

namespace cecbs {

// solve() with settings.algorithm = "grid-cbs": grid CBS as above, with the grid
// of settings.grid (GridCbsSettings: cell, inflate) and the search's limits
// (settings.high.time_limit_s, node_limit). Throws std::invalid_argument, beside
// solve()'s reasons, when an agent's body is not a disk (the grid's plans carry
// no headings, so a polygon's could never be checked), when at_goal is vanish or
// anytime is set (it neither vanishes nor improves), and when the grid is too
// large (GridCbsMap::build). Nothing is random (no seed is recorded). Counters:
// high_level_expanded, high_level_generated, low_level_calls,
// low_level_expanded, grid_cols, grid_rows, grid_cells, grid_blocked_cells
// (bodies ignored), high_level_time_s, low_level_time_s, and grid_cbs_objective
// when solved.
SolveResult solve_grid_cbs(const Scenario& scenario, const SolverSettings& settings,
                           const TerminationCondition& stop = TerminationCondition());

}  // namespace cecbs
