// EventNode and EventDocument (yaml_events_internal.hpp): a checked YAML
// document as nodes with yaml-cpp's meanings, built from libyaml's events.

#include <string>

#include "yaml_events_internal.hpp"

namespace cecbs::yaml_io {

namespace {

const std::string kNoText;

// yaml-cpp reads these plain, untagged scalars as null.
bool is_null_text(const std::string& s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

}  // namespace

const std::string& EventNode::Scalar() const {
  return IsScalar() ? d_->scalar : kNoText;
}

const std::string& EventNode::Tag() const {
  return d_ ? d_->tag : kNoText;
}

YAML::Mark EventNode::Mark() const {
  if (!d_ || d_->line < 0) return YAML::Mark::null_mark();
  YAML::Mark m;
  m.line = d_->line;
  m.column = d_->column;
  return m;
}

std::size_t EventNode::size() const {
  if (IsSequence()) return d_->children.size();
  return IsMap() ? d_->children.size() / 2 : 0;
}

EventNode EventNode::operator[](std::size_t k) const {
  return IsSequence() && k < d_->children.size() ? EventNode(d_->children[k]) : EventNode();
}

EventNode::const_iterator EventNode::begin() const {
  return const_iterator(IsMap() ? d_->children.data() : nullptr);
}

EventNode::const_iterator EventNode::end() const {
  return const_iterator(IsMap() ? d_->children.data() + d_->children.size() : nullptr);
}

EventDocument::EventDocument(std::string_view text, const YamlContext& ctx) : text_(text) {
  scan_events(text, ctx, [this](const yaml_event_t& e) { on_event(e); });
  text_ = {};
  lines_ = {};
}

EventNodeData* EventDocument::add_node(const yaml_event_t& e, const yaml_char_t* anchor) {
  EventNodeData& node = nodes_.emplace_back();
  node.line = static_cast<int>(e.start_mark.line);
  node.column = static_cast<int>(e.start_mark.column);
  if (open_.empty())
    root_ = &node;
  else
    open_.back()->children.push_back(&node);
  // yaml-cpp names the node before it reads what is inside.
  if (anchor) anchors_[std::string(event_text(anchor))] = &node;
  return &node;
}

// libyaml places an empty value just after the ':' or '-' before it, yaml-cpp
// at the token after it (past spaces, line breaks and comments), and the
// readers' messages point there.
void EventDocument::place_at_next_token(EventNodeData& node) const {
  if (lines_.empty()) {
    lines_.push_back(0);
    for (std::size_t k = 0; k < text_.size(); ++k)
      if (text_[k] == '\n') lines_.push_back(k + 1);
  }
  auto line = static_cast<std::size_t>(node.line);
  std::size_t at = line < lines_.size() ? lines_[line] : text_.size();
  // Columns count characters; a UTF-8 character's later bytes are 10xxxxxx.
  const auto continues = [&](std::size_t k) { return (static_cast<unsigned char>(text_[k]) & 0xC0) == 0x80; };
  for (int c = 0; c < node.column && at < text_.size(); ++c)
    for (++at; at < text_.size() && continues(at);) ++at;
  std::size_t column = static_cast<std::size_t>(node.column);
  while (at < text_.size()) {
    const char ch = text_[at];
    if (ch == '#') {
      while (at < text_.size() && text_[at] != '\n') ++at;
    } else if (ch == '\n') {
      ++line;
      column = 0;
      ++at;
    } else if (ch == ' ' || ch == '\t' || ch == '\r') {
      ++column;
      ++at;
    } else {
      break;
    }
  }
  node.line = static_cast<int>(line);
  node.column = static_cast<int>(column);
}

void EventDocument::on_event(const yaml_event_t& e) {
  if (done_) return;
  switch (e.type) {
    case YAML_SCALAR_EVENT: {
      const auto& s = e.data.scalar;
      EventNodeData* node = add_node(e, s.anchor);
      node->scalar.assign(reinterpret_cast<const char*>(s.value), s.length);
      const bool plain = s.style == YAML_PLAIN_SCALAR_STYLE;
      if (s.tag) {
        node->tag = event_text(s.tag);
        node->type = YAML::NodeType::Scalar;
      } else if (plain && is_null_text(node->scalar)) {
        node->scalar.clear();
        if (s.length == 0 && !s.anchor) place_at_next_token(*node);
      } else {
        node->tag = plain ? "?" : "!";
        node->type = YAML::NodeType::Scalar;
      }
      break;
    }
    case YAML_SEQUENCE_START_EVENT:
    case YAML_MAPPING_START_EVENT: {
      const bool list = e.type == YAML_SEQUENCE_START_EVENT;
      const yaml_char_t* tag = list ? e.data.sequence_start.tag : e.data.mapping_start.tag;
      EventNodeData* node = add_node(e, list ? e.data.sequence_start.anchor : e.data.mapping_start.anchor);
      node->type = list ? YAML::NodeType::Sequence : YAML::NodeType::Map;
      node->tag = tag ? event_text(tag) : "?";
      open_.push_back(node);
      break;
    }
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT:
      open_.pop_back();
      break;
    case YAML_ALIAS_EVENT: {
      // scan_events has refused an undefined anchor before this event comes.
      const EventNodeData* target = anchors_.at(std::string(event_text(e.data.alias.anchor)));
      if (open_.empty())
        root_ = target;
      else
        open_.back()->children.push_back(target);
      break;
    }
    case YAML_DOCUMENT_END_EVENT:
      done_ = true;
      break;
    default:
      break;
  }
}

}  // namespace cecbs::yaml_io
