// read_body_spec: the shape and heading keys of the scenario format.

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "yaml_body_internal.hpp"

namespace cecbs::yaml_io {

namespace {

const std::vector<std::string> kShapeKeys{"type", "radius", "size", "vertices"};
const std::vector<std::string> kShapeTypes{"disk", "box", "polygon"};

// Only the keys of the shape's own type may appear.
void expect_keys_of(const YamlContext& ctx, const MapView& shape, const std::string& type, const char* key) {
  for (const MapView::Entry& e : shape.entries()) {
    if (e.key == "type" || e.key == key) continue;
    ctx.fail(e.key_node, shape.field(e.key),
             "key '" + e.key + "' does not belong to a shape of type " + type + " (it takes '" + key + "')");
  }
}

Body read_shape(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  const MapView shape(ctx, node, field, &kShapeKeys);
  const YAML::Node& type_node = shape.require("type");
  const std::string type = read_text(ctx, type_node, shape.field("type"));
  if (type == "disk") {
    expect_keys_of(ctx, shape, type, "radius");
    return Body::disk(read_positive(ctx, shape.require("radius"), shape.field("radius"), "radius"));
  }
  if (type == "box") {
    expect_keys_of(ctx, shape, type, "size");
    const YAML::Node& size_node = shape.require("size");
    if (!size_node.IsSequence() || size_node.size() != 2)
      ctx.fail(size_node, shape.field("size"), "expected [length, width], got " + describe(size_node));
    const double length = read_positive(ctx, size_node[0], field_index(shape.field("size"), 0), "length");
    const double width = read_positive(ctx, size_node[1], field_index(shape.field("size"), 1), "width");
    return Body::box(length, width);
  }
  if (type == "polygon") {
    expect_keys_of(ctx, shape, type, "vertices");
    const YAML::Node& list = shape.require("vertices");
    std::vector<Vec2> vertices =
        read_point_list(ctx, list, shape.field("vertices"), limits::kMaxPolygonVertices, "vertices");
    try {
      return Body::polygon(std::move(vertices));
    } catch (const std::invalid_argument& e) {
      ctx.fail(list, shape.field("vertices"), e.what());
    }
  }
  ctx.fail(type_node, shape.field("type"),
           "unknown shape type '" + type + "' (expected disk, box or polygon)");
}

}  // namespace

BodySpec read_body_spec(const YamlContext& ctx, const MapView& view, const BodySpec* inherited) {
  BodySpec out;
  const YAML::Node* radius = view.find("radius");
  const YAML::Node* shape = view.find("shape");
  if (radius && shape) ctx.fail(*shape, view.field("shape"), "give either 'radius' or 'shape', not both");
  if (radius) out.body = Body::disk(read_positive(ctx, *radius, view.field("radius"), "radius"));
  if (shape) out.body = read_shape(ctx, *shape, view.field("shape"));
  if (const YAML::Node* heading = view.find("heading")) {
    const std::string text = read_text(ctx, *heading, view.field("heading"));
    if (text == "tangent")
      out.heading = HeadingMode::Tangent;
    else if (text == "fixed")
      out.heading = HeadingMode::Fixed;
    else
      ctx.fail(*heading, view.field("heading"), "unknown heading '" + text + "' (expected tangent or fixed)");
  }
  if (const YAML::Node* theta = view.find("theta")) {
    const std::optional<HeadingMode> in_force = out.heading ? out.heading
                                                : inherited ? inherited->heading
                                                            : std::nullopt;
    if (in_force != HeadingMode::Fixed)
      ctx.fail(*theta, view.field("theta"), "theta requires heading: fixed");
    out.theta = read_number(ctx, *theta, view.field("theta")) * std::numbers::pi / 180.0;
  }
  return out;
}

}  // namespace cecbs::yaml_io
