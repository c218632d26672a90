#pragma once
// libyaml's event parser behind the YAML readers of formats/ (private, like
// yaml_util_internal.hpp: libyaml is a private dependency of cecbs_formats).
//
// scan_events is the check every YAML text passes before yaml-cpp or the
// event tree below reads it: libyaml parses it in one pass, in memory bounded
// by the text, and it is refused with an InputError at its line and column when
// it is not valid YAML, holds more than one document, nests deeper than
// limits::kMaxYamlDepth or names an undefined anchor, or when its aliases
// expand it to more than its size in bytes plus limits::kAliasNodeSlack nodes.
//
// EventDocument reads a checked text into nodes that answer the subset of
// yaml-cpp's Node interface the readers use (Type, Scalar, Tag, Mark, size,
// operator[], map iteration), with yaml-cpp's meanings: a plain untagged
// scalar is tagged "?", a quoted one "!", an untagged "", "~", "null", "Null"
// or "NULL" is a null, and an alias is the node it names (not a copy). The
// readers' helpers (yaml_util_internal.hpp) take either kind of node.

#include <yaml-cpp/yaml.h>
#include <yaml.h>

#include <cstddef>
#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace cecbs::yaml_io {

class YamlContext;

// The text of an event's anchor, tag or alias ("" for none).
inline std::string_view event_text(const yaml_char_t* s) {
  return s ? reinterpret_cast<const char*>(s) : "";
}

// Parses `text` and hands every event to `visit` (which may be empty), in
// order, after the checks above; throws InputError naming ctx.source().
using EventVisitor = std::function<void(const yaml_event_t&)>;
void scan_events(std::string_view text, const YamlContext& ctx, const EventVisitor& visit = {});

struct EventNodeData {
  YAML::NodeType::value type = YAML::NodeType::Null;
  std::string scalar;
  std::string tag;
  int line = -1;  // 0-based, as in YAML::Mark; -1 when unknown
  int column = -1;
  std::vector<const EventNodeData*> children;  // list items; a map's keys and values alternately
};

// A handle on a node of an EventDocument (which must outlive it); the default
// one is undefined, as yaml-cpp's answer for a missing node.
class EventNode {
 public:
  EventNode() = default;
  explicit EventNode(const EventNodeData* data) : d_(data) {}

  YAML::NodeType::value Type() const { return d_ ? d_->type : YAML::NodeType::Undefined; }
  bool IsDefined() const { return d_ != nullptr; }
  bool IsNull() const { return Type() == YAML::NodeType::Null; }
  bool IsScalar() const { return Type() == YAML::NodeType::Scalar; }
  bool IsSequence() const { return Type() == YAML::NodeType::Sequence; }
  bool IsMap() const { return Type() == YAML::NodeType::Map; }
  const std::string& Scalar() const;
  const std::string& Tag() const;
  YAML::Mark Mark() const;
  // Items of a list, entries of a map, 0 otherwise.
  std::size_t size() const;
  // Item k of a list; undefined beyond it or for another node.
  EventNode operator[](std::size_t k) const;

  // A map's entries as (key, value) pairs, in the file's order.
  class const_iterator {
   public:
    const_iterator(const EventNodeData* const* at) : at_(at) {}
    std::pair<EventNode, EventNode> operator*() const { return {EventNode(at_[0]), EventNode(at_[1])}; }
    const_iterator& operator++() {
      at_ += 2;
      return *this;
    }
    bool operator!=(const const_iterator& other) const { return at_ != other.at_; }

   private:
    const EventNodeData* const* at_;
  };
  const_iterator begin() const;
  const_iterator end() const;

 private:
  const EventNodeData* d_ = nullptr;
};

// The one document of a YAML text, read through scan_events.
class EventDocument {
 public:
  EventDocument(std::string_view text, const YamlContext& ctx);
  EventDocument(const EventDocument&) = delete;
  EventDocument& operator=(const EventDocument&) = delete;

  // The document's root; a null node without a mark when the text has no document.
  EventNode root() const { return EventNode(root_); }

 private:
  void on_event(const yaml_event_t& event);
  EventNodeData* add_node(const yaml_event_t& event, const yaml_char_t* anchor);
  void place_at_next_token(EventNodeData& node) const;

  std::deque<EventNodeData> nodes_;  // stable addresses for the handles
  EventNodeData empty_;
  const EventNodeData* root_ = &empty_;
  std::vector<EventNodeData*> open_;  // collections being read, innermost last
  std::unordered_map<std::string, const EventNodeData*> anchors_;
  bool done_ = false;                       // the first document is complete
  std::string_view text_;                   // while the constructor reads it
  mutable std::vector<std::size_t> lines_;  // byte offset of each line of text_, once needed
};

}  // namespace cecbs::yaml_io
