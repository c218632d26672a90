// scan_events (yaml_events_internal.hpp): libyaml's parser, and the checks
// every YAML text passes before a reader builds nodes from it.

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/formats/yaml_check.hpp"
#include "yaml_events_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs::yaml_io {

namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) {
    if (!yaml_parser_initialize(&parser_)) throw std::bad_alloc();
    yaml_parser_set_input_string(&parser_, reinterpret_cast<const unsigned char*>(text.data()), text.size());
  }
  ~Parser() { yaml_parser_delete(&parser_); }
  Parser(const Parser&) = delete;
  Parser& operator=(const Parser&) = delete;

  bool next(yaml_event_t& event) { return yaml_parser_parse(&parser_, &event) != 0; }
  const yaml_parser_t& state() const { return parser_; }

 private:
  yaml_parser_t parser_;
};

struct Event {
  yaml_event_t event;
  Event() = default;
  Event(const Event&) = delete;
  Event& operator=(const Event&) = delete;
  ~Event() { yaml_event_delete(&event); }
};

SourceMark at(const YamlContext& ctx, const yaml_mark_t& m) {
  return SourceMark{ctx.source(), static_cast<int>(m.line) + 1, static_cast<int>(m.column) + 1};
}

// A reader error (bad UTF-8, a control character) has a byte offset, not a mark.
SourceMark at_offset(const YamlContext& ctx, std::string_view text, std::size_t offset) {
  SourceMark mark{ctx.source(), 1, 1};
  for (std::size_t k = 0; k < offset && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++mark.line;
      mark.column = 1;
    } else {
      ++mark.column;
    }
  }
  return mark;
}

// The 0-based column of the first tab in the indentation (the leading blanks)
// of line `line` (0-based) of `text`, if the error at `column` lies within or
// just after that indentation: libyaml's "found character that cannot start
// any token" there means a tab, which YAML does not allow for indenting.
std::optional<std::size_t> indentation_tab(std::string_view text, std::size_t line, std::size_t column) {
  std::size_t begin = 0;
  for (std::size_t k = 0; k < line; ++k) {
    begin = text.find('\n', begin);
    if (begin == std::string_view::npos) return std::nullopt;
    ++begin;
  }
  const std::size_t end = std::min(text.find_first_not_of(" \t", begin), text.size());
  const std::size_t tab = text.substr(begin, end - begin).find('\t');
  if (tab == std::string_view::npos || column > end - begin) return std::nullopt;
  return tab;
}

[[noreturn]] void syntax_error(const YamlContext& ctx, std::string_view text, const yaml_parser_t& p) {
  if (p.error != YAML_READER_ERROR)
    if (const auto tab = indentation_tab(text, p.problem_mark.line, p.problem_mark.column))
      throw InputError(
          SourceMark{ctx.source(), static_cast<int>(p.problem_mark.line) + 1, static_cast<int>(*tab) + 1}, "",
          "YAML syntax error: a tab in the indentation (YAML indents with spaces only)");
  std::string problem = p.problem ? p.problem : "the parser ran out of memory";
  // yaml-cpp's words for the two unclosed flow collections, which the messages have always used.
  if (problem == "did not find expected ',' or ']'") {
    problem = "end of sequence flow not found";
  } else if (problem == "did not find expected ',' or '}'") {
    problem = "end of map flow not found";
  } else if (p.context) {
    problem += " (" + std::string(p.context) + " at line " + std::to_string(p.context_mark.line + 1) + ")";
  }
  const SourceMark mark =
      p.error == YAML_READER_ERROR ? at_offset(ctx, text, p.problem_offset) : at(ctx, p.problem_mark);
  throw InputError(mark, "", "YAML syntax error: " + problem);
}

// Counts the nodes of the stream as if every alias were a copy of its node, and
// stops at the first node past the budget. An anchor's size is known when its
// node ends; an alias met inside the node it names (yaml-cpp reads that as the
// node itself, a cycle) counts as unbounded.
class NodeBudget {
 public:
  NodeBudget(const YamlContext& ctx, std::size_t budget) : ctx_(ctx), budget_(budget) {}

  void on_event(const yaml_event_t& e) {
    switch (e.type) {
      case YAML_DOCUMENT_START_EVENT:
        sizes_.clear();
        break;
      case YAML_SCALAR_EVENT:
        add(1, e.start_mark);
        if (e.data.scalar.anchor) sizes_[std::string(event_text(e.data.scalar.anchor))] = 1;
        break;
      case YAML_SEQUENCE_START_EVENT:
        open(event_text(e.data.sequence_start.anchor), e.start_mark);
        break;
      case YAML_MAPPING_START_EVENT:
        open(event_text(e.data.mapping_start.anchor), e.start_mark);
        break;
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT:
        if (!open_.back().first.empty()) sizes_[open_.back().first] = count_ - open_.back().second;
        open_.pop_back();
        break;
      case YAML_ALIAS_EVENT: {
        const auto it = sizes_.find(std::string(event_text(e.data.alias.anchor)));
        if (it == sizes_.end())
          throw InputError(at(ctx_, e.start_mark), "",
                           "YAML syntax error: the referenced anchor '" +
                               std::string(event_text(e.data.alias.anchor)) + "' is not defined");
        add(it->second, e.start_mark);
        break;
      }
      default:
        break;
    }
  }

 private:
  static constexpr std::size_t kUnbounded = std::numeric_limits<std::size_t>::max();

  void add(std::size_t nodes, const yaml_mark_t& m) {
    if (nodes > budget_ - count_)
      throw InputError(at(ctx_, m), "",
                       "YAML aliases expand the document to more than " + std::to_string(budget_) +
                           " nodes (its size in bytes plus " + std::to_string(limits::kAliasNodeSlack) +
                           "); write repeated parts out instead of nesting aliases (*name)");
    count_ += nodes;
  }

  void open(std::string_view anchor, const yaml_mark_t& m) {
    if (open_.size() >= limits::kMaxYamlDepth)
      throw InputError(at(ctx_, m), "",
                       "YAML lists and maps nest deeper than the limit of " +
                           std::to_string(limits::kMaxYamlDepth) + " levels");
    open_.emplace_back(std::string(anchor), count_);
    add(1, m);
    if (!anchor.empty()) sizes_[std::string(anchor)] = kUnbounded;
  }

  const YamlContext& ctx_;
  std::size_t budget_;
  std::size_t count_ = 0;
  std::vector<std::pair<std::string, std::size_t>> open_;  // anchor ("" if none), count before the node
  std::unordered_map<std::string, std::size_t> sizes_;     // anchor -> nodes of its node
};

bool is_node(const yaml_event_t& e) {
  return e.type == YAML_SCALAR_EVENT || e.type == YAML_SEQUENCE_START_EVENT ||
         e.type == YAML_MAPPING_START_EVENT || e.type == YAML_ALIAS_EVENT;
}

}  // namespace

void scan_events(std::string_view text, const YamlContext& ctx, const EventVisitor& visit) {
  Parser parser(text);
  NodeBudget budget(ctx, text.size() + limits::kAliasNodeSlack);
  std::size_t documents = 0;
  std::optional<SourceMark> second_root;  // where the second document begins, for the message
  for (bool end = false; !end;) {
    Event e;
    if (!parser.next(e.event)) syntax_error(ctx, text, parser.state());
    budget.on_event(e.event);
    if (e.event.type == YAML_DOCUMENT_START_EVENT) ++documents;
    if (documents == 2 && !second_root && is_node(e.event)) second_root = at(ctx, e.event.start_mark);
    if (visit) visit(e.event);
    end = e.event.type == YAML_STREAM_END_EVENT;
  }
  // A second document would be ignored silently by a reader of one.
  if (documents > 1)
    throw InputError(second_root.value_or(SourceMark{ctx.source(), 0, 0}), "",
                     "expected one YAML document, found " + std::to_string(documents));
}

}  // namespace cecbs::yaml_io

namespace cecbs {

void check_yaml_text(std::string_view text, const std::string& source) {
  yaml_io::scan_events(text, yaml_io::YamlContext(source));
}

}  // namespace cecbs
