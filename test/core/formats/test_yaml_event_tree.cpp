#include <catch2/catch.hpp>

#include <string>

#include "yaml_events_internal.hpp"
#include "yaml_util_internal.hpp"

using namespace cecbs;
using yaml_io::EventDocument;
using yaml_io::EventNode;

namespace {

// The readers must not tell an EventNode from yaml-cpp's node for the same text.
void require_same(const EventNode& e, const YAML::Node& y, const std::string& where) {
  INFO(where);
  REQUIRE(e.Type() == y.Type());
  CHECK(e.Tag() == y.Tag());
  CHECK(e.Scalar() == y.Scalar());
  CHECK(e.Mark().line == y.Mark().line);
  CHECK(e.Mark().column == y.Mark().column);
  REQUIRE(e.size() == y.size());
  if (e.IsSequence())
    for (std::size_t k = 0; k < e.size(); ++k)
      require_same(e[k], y[k], where + "[" + std::to_string(k) + "]");
  if (e.IsMap()) {
    auto yi = y.begin();
    for (const auto& pair : e) {
      require_same(pair.first, yi->first, where + " key");
      require_same(pair.second, yi->second, where + "." + pair.first.Scalar());
      ++yi;
    }
  }
}

void check_same(const std::string& text) {
  const yaml_io::YamlContext ctx("t.yaml");
  const EventDocument doc(text, ctx);
  const YAML::Node y = YAML::Load(text);
  require_same(doc.root(), y, text);
  CHECK(yaml_io::flow_text(doc.root()) == yaml_io::flow_text(y));
}

}  // namespace

TEST_CASE("event nodes read like yaml-cpp's: scalars, nulls, quotes and tags", "[yaml_event_tree]") {
  check_same("a: 1\nb: -2.5e-3\nc: text with spaces\nd: 'single'\ne: \"double\\tq\"\n");
  check_same("a: ~\nb: null\nc:\nd: NULL\ne: nULL\nf: ''\ng: \"\"\nh: !!null x\n");
  check_same("a: !sec 0\nb: !!str 3\nc: !<verbatim> v\nd: ! x\ne: !t [1, 2]\nf: !m {k: v}\n");
  check_same("- 1\n- [2, 3]\n- {x: 1, y: 2}\n-\n- - nested\n  - block\n");
  check_same("k: |\n  literal\n  text\nf: >\n  folded\n  text\n");
  check_same("a:\n  b:\n    c:\n      - {x: 1, y: 2, t: 0, theta: 0.5}\n  d: [[0, 0], [1, 1]]\n");
}

TEST_CASE("event nodes read like yaml-cpp's: anchors, aliases, empty values, marks", "[yaml_event_tree]") {
  check_same("a: &x [1, 2]\nb: *x\nc: &s v\nd: *s\ne: &e\nf: *e\n");
  check_same("a: &m {k: 1}\nb: [*m, *m]\n");
  check_same("a:\nb:\n  c:\n  d: 1\ne:\n");
  check_same("{a: , b: 1}\n");
  check_same("- {x: , y: 1}\n- [1, 2]\n");
  check_same("a: # a comment\n  # another\nb: 1\n\u00e9:\nc: 2\n");
  check_same("[a, b, [c, {d: e}]]\n");
  check_same("---\nx: 1\n...\n");
}

TEST_CASE("a text without a document reads as a null without a mark", "[yaml_event_tree]") {
  const yaml_io::YamlContext ctx("t.yaml");
  for (const std::string text : {"", "# comment\n"}) {
    const EventDocument doc(text, ctx);
    CHECK(doc.root().IsNull());
    CHECK(ctx.mark(doc.root()).str() == "t.yaml");
  }
  const EventDocument doc("a: 1\n", ctx);
  CHECK_FALSE(doc.root()[0].IsDefined());
  CHECK(doc.root().size() == 1);
}
