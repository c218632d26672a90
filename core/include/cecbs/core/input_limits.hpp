#pragma once
// The bounds every reader of cecbs input enforces (scenario, solution and
// MovingAI files, and the generator's settings), so that no input, however
// written, makes a reader run or allocate without bound. Each is checked while
// reading and refused with an InputError naming the file, line and field.
// README.md ("Limits") lists them for users.

#include <cstddef>
#include <cstdint>

namespace cecbs::limits {

// Bytes of one input file. At most this many plus one are read, so a device
// such as /dev/zero or an endless pipe is refused, not read until memory runs
// out. 64 MiB: the YAML readers hold ~60 bytes per byte of text, so even this
// may take ~4 GB; the largest shipped file is under 1 MiB.
inline constexpr std::uint64_t kMaxInputBytes = 64ull << 20;

// |value| of every coordinate, length (radius, box side, bounds size), speed
// and time read from a file [length units, time units]. 1e12 keeps every
// derived quantity (squared distances, cell and slab counts, times of travel)
// far inside the range of a double and of 64-bit counts.
inline constexpr double kMaxMagnitude = 1e12;
// The least radius, box side and speed: 1 / kMaxMagnitude, so that a length
// over a speed, or a map side over a radius, stays below 1e24.
inline constexpr double kMinPositive = 1e-12;

// YAML nodes a document may expand to through aliases (*name), beyond one node
// per byte of its text, which no alias-free document exceeds. Nested aliases
// expand exponentially: this stops them before the readers walk the copies.
inline constexpr std::size_t kAliasNodeSlack = 100000;
// Lists and maps nested in one another in a YAML document. Readers of nested
// nodes recurse; 1000 levels keep that far inside any thread's stack, and no
// cecbs format nests deeper than 6 (a polygon vertex: root, agents, agent, shape, vertices, point).
inline constexpr std::size_t kMaxYamlDepth = 1000;

// Counts of list entries.
inline constexpr std::size_t kMaxAgents = 100000;
inline constexpr std::size_t kMaxObstacles = 1000000;
inline constexpr std::size_t kMaxPolygonVertices = 1000;
// Points of one agent's schedule, raw path, spline knots or control points.
inline constexpr std::size_t kMaxPathPoints = 10000000;

}  // namespace cecbs::limits
