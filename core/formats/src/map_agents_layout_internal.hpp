#pragma once
// Private to cecbs_formats: the file layout that libMultiRobotPlanning's
// instances and CL-CBS's share, `map: {dimensions, obstacles}` and
// `agents: [{name, start, goal}]` (their points differ: grid cells, poses).

#include <string>
#include <vector>

namespace cecbs::detail {

inline const std::vector<std::string> kLayoutTopKeys{"map", "agents"};
inline const std::vector<std::string> kLayoutMapKeys{"dimensions", "obstacles"};
inline const std::vector<std::string> kLayoutAgentKeys{"name", "start", "goal"};

}  // namespace cecbs::detail
