#pragma once
// Private helpers of the YAML readers and writers of formats/ (scenario and
// solution formats). Not installed: yaml-cpp is a private dependency of
// cecbs_formats, so nothing here may leak into a public header.
//
// Every reading helper throws cecbs::InputError naming the source, the 1-based
// line and column of the offending node (yaml-cpp marks are 0-based) and the
// field path, e.g. "agents[2].radius".
//
// The helpers that take a node are templates over the node type: yaml-cpp's
// YAML::Node or the EventNode of yaml_events_internal.hpp, with which the
// solution reader reads large files; yaml_util.cpp and yaml_format.cpp
// instantiate both.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/core/number_text.hpp"
#include "cecbs/core/source_mark.hpp"

namespace cecbs::yaml_io {

// The name of the text being read ("" for unnamed input) and how to point into it.
class YamlContext {
 public:
  explicit YamlContext(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  // The node's place, 1-based; line and column 0 when the parser does not know it.
  template <class Node>
  SourceMark mark(const Node& node) const {
    if (!node.IsDefined()) return SourceMark{source_, 0, 0};
    return mark(node.Mark());
  }
  SourceMark mark(const YAML::Mark& m) const;
  template <class Node>
  [[noreturn]] void fail(const Node& at, const std::string& field, const std::string& message) const {
    throw InputError(mark(at), field, message);
  }

 private:
  std::string source_;
};

// The whole file as text. Throws InputError (no line) when it cannot be read or
// holds more than max_bytes, of which at most max_bytes + 1 are read.
std::string read_text_file(const std::string& path, std::uint64_t max_bytes = limits::kMaxInputBytes);
// Parses one YAML document with yaml-cpp, after the checks of scan_events
// (yaml_events_internal.hpp): a syntax error becomes an InputError at its mark,
// and so do a second document, nesting deeper than limits::kMaxYamlDepth and a
// document whose aliases expand it to more than its size in bytes plus
// limits::kAliasNodeSlack nodes.
YAML::Node load_document(const std::string& text, const YamlContext& ctx);

// "agents" + "radius" -> "agents.radius"; "" + "map" -> "map".
std::string field_key(const std::string& parent, std::string_view key);
// "agents" + 2 -> "agents[2]".
std::string field_index(const std::string& parent, std::size_t index);
// How a node looks, for messages: "nothing", "'abc'", "a list of 3 items", "a map".
template <class Node>
std::string describe(const Node& node);

// Throws "expected <what>, got <describe(node)>" unless the node has that type.
template <class Node>
void expect_map(const YamlContext& ctx, const Node& node, const std::string& field);
template <class Node>
void expect_list(const YamlContext& ctx, const Node& node, const std::string& field);
// expect_list, and "a list of 1001 <what>, more than the limit of 1000" beyond max_items.
template <class Node>
void expect_list_of_at_most(const YamlContext& ctx, const Node& node, const std::string& field,
                            std::size_t max_items, const std::string& what);

// Numbers are plain scalars: a quoted ("5") or tagged (!meters 2) one is refused
// with "expected a number, got the string \"5\"" or "... tagged '!meters'".
// A finite number (YAML 1.2 core forms: 12, -3.5, 1e-3, 1.0e+11) of magnitude
// at most limits::kMaxMagnitude: every number read this way is a coordinate,
// length, speed, time or angle. NaN (".nan"), infinities (".inf", "-.inf") and
// larger numbers are rejected with their own messages.
template <class Node>
double read_number(const YamlContext& ctx, const Node& node, const std::string& field);
// read_number, and > 0 and at least limits::kMinPositive ("<name> must be > 0 (got -1)").
template <class Node>
double read_positive(const YamlContext& ctx, const Node& node, const std::string& field,
                     const std::string& name);
// A number that may also be ".nan", ".inf" or "-.inf" (statistics that round-trip).
template <class Node>
double read_any_number(const YamlContext& ctx, const Node& node, const std::string& field);
// A non-negative integer that fits in 64 bits, written in decimal.
template <class Node>
std::uint64_t read_unsigned(const YamlContext& ctx, const Node& node, const std::string& field);
// A non-empty scalar, as written (quotes removed).
template <class Node>
std::string read_text(const YamlContext& ctx, const Node& node, const std::string& field);
// A point [x, y]: a list of exactly two finite numbers.
template <class Node>
Vec2 read_point(const YamlContext& ctx, const Node& node, const std::string& field);
// Lists of at most max_items numbers or points (expect_list_of_at_most names them `what`).
template <class Node>
std::vector<double> read_number_list(const YamlContext& ctx, const Node& node, const std::string& field,
                                     std::size_t max_items, const std::string& what);
template <class Node>
std::vector<Vec2> read_point_list(const YamlContext& ctx, const Node& node, const std::string& field,
                                  std::size_t max_items, const std::string& what);

// The entries of one YAML map, checked once: keys are scalars, none repeats, and
// (when `known` is given) every key is known, else "unknown key 'raduis' (did you
// mean 'radius'?)" at the key. Entries keep the file's order.
template <class Node>
class BasicMapView {
 public:
  struct Entry {
    std::string key;
    Node key_node;
    Node value;
  };

  // `node` must be a map (a null node is read as an empty map when
  // `null_is_empty`); `known` == nullptr accepts any key. `noun` names the keys
  // in the duplicate message ("duplicate agent name 'a0' ...").
  BasicMapView(const YamlContext& ctx, const Node& node, std::string field,
               const std::vector<std::string>* known, bool null_is_empty = false,
               std::string_view noun = "key");

  // The value of `key`, or nullptr when it is absent.
  const Node* find(std::string_view key) const;
  // The value of `key`; throws "missing key '<key>'" at the map when absent.
  const Node& require(std::string_view key) const;
  // The field path of a key of this map.
  std::string field(std::string_view key) const { return field_key(field_, key); }
  const std::string& field() const { return field_; }
  const Node& node() const { return node_; }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  const YamlContext& ctx_;
  Node node_;
  std::string field_;
  std::vector<Entry> entries_;
  std::unordered_map<std::string, std::size_t> index_;  // key -> entry, for maps with many agents
};
using MapView = BasicMapView<YAML::Node>;

// Re-emits a node as one line of flow-style YAML: plain scalars as written,
// quoted scalars double-quoted, tagged ones as !<tag> "text", [a, b] and {k: v} for collections.
template <class Node>
std::string flow_text(const Node& node);

// Writing. Numbers are format_number and format_point (cecbs/core/number_text.hpp).
// `text` as a YAML scalar: plain when that reads back as the same string
// (identifier-like and not null/true/false/yes/no/on/off), else double-quoted.
std::string format_string(std::string_view text);
// `text` itself when it is one line of YAML that parses as a single value (a
// scalar, [..] or {..}); else the text as a double-quoted string.
std::string format_raw_value(const std::string& text);

}  // namespace cecbs::yaml_io
