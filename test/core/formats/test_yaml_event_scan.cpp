#include <catch2/catch.hpp>

#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/formats/yaml_check.hpp"
#include "yaml_util_internal.hpp"

#include "../../support/nested_aliases.hpp"

using namespace cecbs;

namespace {

std::string check_error(const std::string& text) {
  try {
    check_yaml_text(text, "c.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("check_yaml_text accepted:\n" << text);
  return "";
}

std::string budget_message(std::size_t text_bytes) {
  return "YAML aliases expand the document to more than " +
         std::to_string(text_bytes + limits::kAliasNodeSlack) +
         " nodes (its size in bytes plus 100000); write repeated parts out instead of nesting aliases "
         "(*name)";
}

}  // namespace

TEST_CASE("nested aliases are refused at the alias that passes the budget", "[yaml_event_scan][limits]") {
  // l5 would expand to 10^6 numbers; l4's eighth *l3 (11111 nodes each) is the one past the budget.
  const std::string bomb = "k:\n" + test::nested_aliases(5);
  CHECK(check_error(bomb) == "c.yaml:6:47: " + budget_message(bomb.size()));
  CHECK_NOTHROW(check_yaml_text("k:\n" + test::nested_aliases(3), "c.yaml"));
  // Nine levels, 10^10 nodes if copied: refused as fast as the five.
  const std::string laughs = "k:\n" + test::nested_aliases(9);
  CHECK_THAT(check_error(laughs), Catch::EndsWith(budget_message(laughs.size())));
}

TEST_CASE("an alias inside its own node, or of an undefined anchor, is refused",
          "[yaml_event_scan][limits]") {
  CHECK(check_error("a: &x [*x, *x]\n") == "c.yaml:1:8: " + budget_message(15));
  CHECK(check_error("a: &x {k: *x}\n") == "c.yaml:1:11: " + budget_message(14));
  CHECK(check_error("a: [1, *y]\n") ==
        "c.yaml:1:8: YAML syntax error: the referenced anchor 'y' is not defined");
  // Anchors belong to their document.
  CHECK_THAT(check_error("a: &x 1\n---\nb: *x\n"),
             Catch::EndsWith("the referenced anchor 'x' is not defined"));
}

TEST_CASE("a second document is refused at its root", "[yaml_event_scan]") {
  CHECK(check_error("a: 1\n---\nb: 2\n") == "c.yaml:3:1: expected one YAML document, found 2");
  CHECK(check_error("--- 1\n--- 2\n--- [3]\n") == "c.yaml:2:5: expected one YAML document, found 3");
  CHECK_NOTHROW(check_yaml_text("", "c.yaml"));
  CHECK_NOTHROW(check_yaml_text("# only a comment\n", "c.yaml"));
  CHECK_NOTHROW(check_yaml_text("---\na: 1\n...\n", "c.yaml"));
}

TEST_CASE("text on which yaml-cpp 0.7's LoadAll never returns is refused", "[yaml_event_scan][reject]") {
  // A lone comma, and an unbalanced parenthesis in a plain scalar (yaml-cpp's issues
  // #1040 and #1319): LoadAll appends null documents until memory runs out.
  CHECK(check_error(",") ==
        "c.yaml:1:1: YAML syntax error: did not find expected node content (while parsing a block node at "
        "line 1)");
  CHECK(check_error("\n,\n").rfind("c.yaml:2:1: YAML syntax error: did not find expected node content", 0) ==
        0);
  const std::string falco = "- macro: x\n  condition:\n    (a in (\n\"b\",\n    \"c\"\n    )  )  \n";
  CHECK(check_error(falco) ==
        "c.yaml:4:4: YAML syntax error: could not find expected ':' (while scanning a simple key at line 4)");
  // The readers go through the same check.
  const yaml_io::YamlContext ctx("r.yaml");
  CHECK_THROWS_WITH(yaml_io::load_document(",", ctx),
                    Catch::StartsWith("r.yaml:1:1: YAML syntax error: did not find expected node content"));
}

TEST_CASE("syntax errors keep the words the readers have always used", "[yaml_event_scan][reject]") {
  CHECK(check_error("status: [solved\n") == "c.yaml:2:1: YAML syntax error: end of sequence flow not found");
  CHECK(check_error("a: {b: 1\n") == "c.yaml:2:1: YAML syntax error: end of map flow not found");
  // Bytes that are not UTF-8 are placed by their offset.
  CHECK(
      check_error("a: 1\nb: \xff\n").rfind("c.yaml:2:4: YAML syntax error: invalid leading UTF-8 octet", 0) ==
      0);
}

TEST_CASE("a tab in the indentation is named as a tab, at the tab", "[yaml_event_scan][reject]") {
  const std::string tab = ": YAML syntax error: a tab in the indentation (YAML indents with spaces only)";
  CHECK(check_error("agents:\n\t- {name: a}\n") == "c.yaml:2:1" + tab);  // libyaml: cannot start any token
  CHECK(check_error("map:\n \tbounds: 1\n") == "c.yaml:2:2" + tab);      // after a space
  CHECK(check_error("a:\n  - b: 1\n\t  c: 2\n") == "c.yaml:3:1" + tab);  // libyaml: violates indentation
  // Tabs elsewhere are YAML's business: inside flow collections and quoted text they are allowed.
  CHECK_NOTHROW(check_yaml_text("a: [1,\t2]\nb: \"x\ty\"\n", "c.yaml"));
  // Other errors on an indented line keep libyaml's words.
  CHECK(check_error("a:\n  b: [1\n").find("tab") == std::string::npos);
}

TEST_CASE("nesting deeper than the limit is refused at the first list past it", "[yaml_event_scan][limits]") {
  const std::size_t depth = limits::kMaxYamlDepth;
  CHECK_NOTHROW(check_yaml_text(std::string(depth, '[') + std::string(depth, ']'), "c.yaml"));
  // A megabyte of '[': libyaml's scanner stops at the limit, long before the end.
  CHECK(check_error(std::string(1u << 20, '[')) ==
        "c.yaml:1:1001: YAML lists and maps nest deeper than the limit of 1000 levels");
  CHECK_THAT(check_error(std::string(1u << 20, '{')),
             Catch::EndsWith("deeper than the limit of 1000 levels"));
}
