#pragma once
// A continuous multi-agent problem: the map (bounds and convex obstacles),
// the agents, and the raw `planner:` settings, which the modules that own them
// parse (core holds no planner defaults).

#include <map>
#include <string>
#include <vector>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/obstacle.hpp"
#include "cecbs/core/source_mark.hpp"

namespace cecbs {

struct Map {
  Rect bounds;                      // every body must stay inside
  std::vector<Obstacle> obstacles;  // closed convex sets (boxes, circles, polygons)
};

// One `planner:` entry kept as YAML text with where it was written, so that the
// settings loader of a higher module can parse it and report errors precisely.
struct RawSetting {
  std::string yaml;  // the value, re-emitted as YAML (a scalar or a flow sequence)
  SourceMark mark;
};

struct Scenario {
  Map map;
  std::vector<Agent> agents;
  std::map<std::string, RawSetting> planner;
  std::string source;  // file it was read from ("" if built in code)

  // Index of the agent with this name, or -1.
  int find_agent(const std::string& name) const;
};

}  // namespace cecbs
