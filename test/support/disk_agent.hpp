#pragma once
// A disk agent built in code, for the tests that make scenarios without YAML.

#include <string>

#include "cecbs/core/agent.hpp"

namespace cecbs::test {

inline Agent disk_agent(const std::string& name, Vec2 start, Vec2 goal, double radius, double speed = 1.0) {
  Agent a;
  a.name = name;
  a.start = start;
  a.goal = goal;
  a.body = Body::disk(radius);
  a.speed = speed;
  return a;
}

}  // namespace cecbs::test
