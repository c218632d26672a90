#pragma once
// Private to the scenario reader: the body and heading keys an agent or the
// `defaults` map may carry (README.md, "Scenario format"):
//   radius: R                                   a disk (the historical form)
//   shape: {type: disk, radius: R}
//   shape: {type: box, size: [length, width]}   length along the body x axis
//   shape: {type: polygon, vertices: [[x, y], ...]}
//   heading: tangent | fixed                    default tangent
//   theta: DEG                                  degrees; requires heading: fixed
// Every problem throws InputError at the offending node, naming its field.

#include <optional>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/body.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs::yaml_io {

// The keys read here, for the known-key lists of the maps that hold them.
inline const char* const kBodyKeys[] = {"radius", "shape", "heading", "theta"};

struct BodySpec {
  std::optional<Body> body;            // from radius or shape
  std::optional<HeadingMode> heading;  // from heading
  std::optional<double> theta;         // [rad], from theta [deg]
};

// Reads radius / shape / heading / theta of one map; an agent's map passes the
// defaults' spec as `inherited` (the defaults map itself passes nullptr). Throws
// for `radius` together with `shape` in one map, a bad shape (the message of
// Body's factories, at the shape's node), an unknown heading, a non-finite
// theta, and `theta` where the heading in force (own, else inherited, else
// tangent) is not fixed.
BodySpec read_body_spec(const YamlContext& ctx, const MapView& view, const BodySpec* inherited);

}  // namespace cecbs::yaml_io
