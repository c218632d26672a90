#pragma once
// The check every YAML text passes before yaml-cpp reads it: yaml-cpp's own
// parser has looped or grown without bound on some malformed input, libyaml's
// event parser runs in time and memory linear in the text.

#include <string>
#include <string_view>

namespace cecbs {

// Throws InputError (naming `source`, and the line and column in `text`) unless
// `text` is at most one YAML document that libyaml parses, whose lists and maps
// nest at most limits::kMaxYamlDepth levels, whose aliases name anchors defined
// before them and expand it to at most its size in bytes plus
// limits::kAliasNodeSlack nodes (input_limits.hpp).
void check_yaml_text(std::string_view text, const std::string& source);

}  // namespace cecbs
