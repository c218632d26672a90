#pragma once
// libyaml's event parser behind the YAML readers of core/ (private, like
// yaml_util_internal.hpp: libyaml is a private dependency of cecbs_core).
//
// scan_events is the check every YAML text passes before yaml-cpp reads it:
// libyaml parses it in one pass, in memory bounded by the text, and it is
// refused with an InputError at its line and column when it is not valid YAML,
// holds more than one document, nests deeper than limits::kMaxYamlDepth or
// names an undefined anchor, or when its aliases expand it to more than its
// size in bytes plus limits::kAliasNodeSlack nodes.

#include <yaml.h>

#include <functional>
#include <string>
#include <string_view>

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

}  // namespace cecbs::yaml_io
