// Reading side of the YAML helpers (yaml_util_internal.hpp): marks, files,
// typed values, checked maps.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "cecbs/core/input_limits.hpp"
#include "cecbs/core/suggest.hpp"
#include "yaml_events_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs::yaml_io {

SourceMark YamlContext::mark(const YAML::Mark& m) const {
  // yaml-cpp counts from 0 and uses -1 for "unknown"; SourceMark counts from 1, 0 = unknown.
  SourceMark out{source_, 0, 0};
  if (m.line >= 0) out.line = m.line + 1;
  if (m.line >= 0 && m.column >= 0) out.column = m.column + 1;
  return out;
}

std::string read_text_file(const std::string& path, std::uint64_t max_bytes) {
  const SourceMark where{path, 0, 0};
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(where, "", "cannot read file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(where, "", "cannot read file: " + std::generic_category().message(err));
  }
  // Read in pieces, never more than max_bytes + 1: a device or a pipe has no
  // size to ask for beforehand, and one byte past the cap proves it too large.
  std::string text;
  std::vector<char> piece(std::size_t{1} << 16);
  while (in && text.size() <= max_bytes) {
    const std::uint64_t room = max_bytes + 1 - text.size();
    in.read(piece.data(), static_cast<std::streamsize>(std::min<std::uint64_t>(piece.size(), room)));
    text.append(piece.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(where, "", "cannot read file: read error");
  if (text.size() > max_bytes) {
    const bool whole_mib = max_bytes > 0 && max_bytes % (1u << 20) == 0;
    throw InputError(where, "",
                     "the file is larger than the input limit of " + std::to_string(max_bytes) + " bytes" +
                         (whole_mib ? " (" + std::to_string(max_bytes >> 20) + " MiB)" : std::string()));
  }
  return text;
}

YAML::Node load_document(const std::string& text, const YamlContext& ctx) {
  // yaml-cpp only sees text libyaml has parsed: yaml-cpp's own parser has
  // looped or grown without bound on some malformed input.
  scan_events(text, ctx);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(ctx.mark(e.mark), "", "YAML syntax error: " + e.msg);
  }
}

std::string field_key(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string field_index(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

template <class Node>
std::string describe(const Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

template <class Node>
void expect_map(const YamlContext& ctx, const Node& node, const std::string& field) {
  if (!node.IsMap()) ctx.fail(node, field, "expected a map, got " + describe(node));
}

template <class Node>
void expect_list(const YamlContext& ctx, const Node& node, const std::string& field) {
  if (!node.IsSequence()) ctx.fail(node, field, "expected a list, got " + describe(node));
}

namespace {

enum class NumberKind { Finite, NaN, Infinite, OutOfRange, Invalid };

struct ParsedNumber {
  NumberKind kind = NumberKind::Invalid;
  double value = 0.0;
};

// The YAML 1.2 core schema's int and float forms, decimal only.
ParsedNumber parse_number(std::string_view s) {
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return {NumberKind::NaN, std::nan("")};
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  const double sign = negative ? -1.0 : 1.0;
  if (s == ".inf" || s == ".Inf" || s == ".INF")
    return {NumberKind::Infinite, sign * std::numeric_limits<double>::infinity()};
  // from_chars alone would also take "inf", "nan" or "infinity", which YAML reads as strings.
  const bool starts_numeric =
      !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) ||
                     (s[0] == '.' && s.size() > 1 && std::isdigit(static_cast<unsigned char>(s[1]))));
  if (!starts_numeric) return {};
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ptr != s.data() + s.size()) return {};
  if (ec == std::errc::result_out_of_range) return {NumberKind::OutOfRange, 0.0};
  if (ec != std::errc()) return {};
  return {NumberKind::Finite, sign * value};
}

// A number must be a plain scalar: a quoted "5" is a string, and a tagged
// !meters 2 is whatever its tag says, neither of which the reader may guess at.
template <class Node>
void expect_plain(const YamlContext& ctx, const Node& node, const std::string& field,
                  const std::string& expected) {
  if (!node.IsScalar()) ctx.fail(node, field, "expected " + expected + ", got " + describe(node));
  if (node.Tag() == "?") return;
  if (node.Tag() == "!")
    ctx.fail(node, field,
             "expected " + expected + ", got the string \"" + node.Scalar() + "\" (numbers are not quoted)");
  ctx.fail(node, field,
           "expected " + expected + ", got " + describe(node) + " tagged '" + node.Tag() +
               "' (numbers carry no tag)");
}

template <class Node>
ParsedNumber scalar_number(const YamlContext& ctx, const Node& node, const std::string& field) {
  expect_plain(ctx, node, field, "a number");
  const ParsedNumber parsed = parse_number(node.Scalar());
  if (parsed.kind == NumberKind::Invalid) ctx.fail(node, field, "expected a number, got " + describe(node));
  if (parsed.kind == NumberKind::OutOfRange)
    ctx.fail(node, field, "number " + describe(node) + " is out of the range of a double");
  return parsed;
}

}  // namespace

template <class Node>
double read_number(const YamlContext& ctx, const Node& node, const std::string& field) {
  const ParsedNumber parsed = scalar_number(ctx, node, field);
  if (parsed.kind == NumberKind::NaN)
    ctx.fail(node, field, "expected a finite number, got NaN (" + describe(node) + ")");
  if (parsed.kind == NumberKind::Infinite)
    ctx.fail(node, field, "expected a finite number, got infinity (" + describe(node) + ")");
  if (std::abs(parsed.value) > limits::kMaxMagnitude)
    ctx.fail(node, field,
             "number " + describe(node) + " exceeds the limit of " + format_number(limits::kMaxMagnitude) +
                 " in magnitude (on coordinates, lengths, speeds, times and angles)");
  return parsed.value;
}

template <class Node>
double read_positive(const YamlContext& ctx, const Node& node, const std::string& field,
                     const std::string& name) {
  const double value = read_number(ctx, node, field);
  if (!(value > 0.0)) ctx.fail(node, field, name + " must be > 0 (got " + format_number(value) + ")");
  if (value < limits::kMinPositive)
    ctx.fail(node, field,
             name + " " + format_number(value) + " is below the limit of " +
                 format_number(limits::kMinPositive) + " on radii, sizes and speeds");
  return value;
}

template <class Node>
void expect_list_of_at_most(const YamlContext& ctx, const Node& node, const std::string& field,
                            std::size_t max_items, const std::string& what) {
  expect_list(ctx, node, field);
  if (node.size() > max_items)
    ctx.fail(node, field,
             "a list of " + std::to_string(node.size()) + " " + what + ", more than the limit of " +
                 std::to_string(max_items));
}

template <class Node>
double read_any_number(const YamlContext& ctx, const Node& node, const std::string& field) {
  return scalar_number(ctx, node, field).value;
}

template <class Node>
std::uint64_t read_unsigned(const YamlContext& ctx, const Node& node, const std::string& field) {
  expect_plain(ctx, node, field, "a non-negative integer below 2^64");
  const std::string text = node.Scalar();
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    ctx.fail(node, field, "expected a non-negative integer below 2^64, got " + describe(node));
  return value;
}

template <class Node>
std::string read_text(const YamlContext& ctx, const Node& node, const std::string& field) {
  if (!node.IsScalar() || node.Scalar().empty())
    ctx.fail(node, field, "expected a non-empty scalar, got " + describe(node));
  return node.Scalar();
}

template <class Node>
Vec2 read_point(const YamlContext& ctx, const Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 2)
    ctx.fail(node, field, "expected a point [x, y] of two numbers, got " + describe(node));
  // x first: the order of a constructor's arguments is unspecified, and the first bad number is reported.
  const double x = read_number(ctx, node[0], field_index(field, 0));
  const double y = read_number(ctx, node[1], field_index(field, 1));
  return Vec2(x, y);
}

template <class Node>
std::vector<double> read_number_list(const YamlContext& ctx, const Node& node, const std::string& field,
                                     std::size_t max_items, const std::string& what) {
  expect_list_of_at_most(ctx, node, field, max_items, what);
  std::vector<double> out;
  out.reserve(node.size());
  for (std::size_t k = 0; k < node.size(); ++k)
    out.push_back(read_number(ctx, node[k], field_index(field, k)));
  return out;
}

template <class Node>
std::vector<Vec2> read_point_list(const YamlContext& ctx, const Node& node, const std::string& field,
                                  std::size_t max_items, const std::string& what) {
  expect_list_of_at_most(ctx, node, field, max_items, what);
  std::vector<Vec2> out;
  out.reserve(node.size());
  for (std::size_t k = 0; k < node.size(); ++k)
    out.push_back(read_point(ctx, node[k], field_index(field, k)));
  return out;
}

template <class Node>
BasicMapView<Node>::BasicMapView(const YamlContext& ctx, const Node& node, std::string field,
                                 const std::vector<std::string>* known, bool null_is_empty,
                                 std::string_view noun)
    : ctx_(ctx), node_(node), field_(std::move(field)) {
  if (null_is_empty && node.IsNull()) return;
  expect_map(ctx, node, field_);
  for (const auto& pair : node) {
    const Node key_node = pair.first;
    if (!key_node.IsScalar()) ctx.fail(key_node, field_, "keys must be scalars, got " + describe(key_node));
    const std::string key = key_node.Scalar();
    // yaml-cpp keeps repeated keys and answers lookups with the first: reject them instead.
    if (const auto seen = index_.find(key); seen != index_.end()) {
      const SourceMark first = ctx.mark(entries_[seen->second].key_node);
      ctx.fail(key_node, field_key(field_, key),
               "duplicate " + std::string(noun) + " '" + key + "' (first given at line " +
                   std::to_string(first.line) + ")");
    }
    if (known) {
      bool is_known = false;
      for (const std::string& k : *known) is_known = is_known || k == key;
      if (!is_known) ctx.fail(key_node, field_key(field_, key), unknown_key_message(key, *known));
    }
    index_.emplace(key, entries_.size());
    entries_.push_back({key, key_node, pair.second});
  }
}

template <class Node>
const Node* BasicMapView<Node>::find(std::string_view key) const {
  const auto it = index_.find(std::string(key));
  return it == index_.end() ? nullptr : &entries_[it->second].value;
}

template <class Node>
const Node& BasicMapView<Node>::require(std::string_view key) const {
  const Node* value = find(key);
  if (!value) ctx_.fail(node_, field_, "missing key '" + std::string(key) + "'");
  return *value;
}

// The readers' two kinds of node (yaml_util_internal.hpp).
#define CECBS_YAML_READ_HELPERS(Node)                                                                     \
  template std::string describe(const Node&);                                                             \
  template void expect_map(const YamlContext&, const Node&, const std::string&);                          \
  template void expect_list(const YamlContext&, const Node&, const std::string&);                         \
  template void expect_list_of_at_most(const YamlContext&, const Node&, const std::string&, std::size_t,  \
                                       const std::string&);                                               \
  template double read_number(const YamlContext&, const Node&, const std::string&);                       \
  template double read_positive(const YamlContext&, const Node&, const std::string&, const std::string&); \
  template double read_any_number(const YamlContext&, const Node&, const std::string&);                   \
  template std::uint64_t read_unsigned(const YamlContext&, const Node&, const std::string&);              \
  template std::string read_text(const YamlContext&, const Node&, const std::string&);                    \
  template Vec2 read_point(const YamlContext&, const Node&, const std::string&);                          \
  template std::vector<double> read_number_list(const YamlContext&, const Node&, const std::string&,      \
                                                std::size_t, const std::string&);                         \
  template std::vector<Vec2> read_point_list(const YamlContext&, const Node&, const std::string&,         \
                                             std::size_t, const std::string&);                            \
  template class BasicMapView<Node>;

CECBS_YAML_READ_HELPERS(YAML::Node)
CECBS_YAML_READ_HELPERS(EventNode)

}  // namespace cecbs::yaml_io
