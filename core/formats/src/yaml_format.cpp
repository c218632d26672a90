// Writing side of the YAML helpers (yaml_util_internal.hpp): numbers, strings
// and raw values as YAML text.

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

#include "yaml_events_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs::yaml_io {

namespace {

bool is_reserved_word(std::string_view text) {
  // Words that YAML 1.1 or 1.2 readers turn into null or booleans when plain.
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* word : {"null", "true", "false", "yes", "no", "on", "off", "y", "n"})
    if (lower == word) return true;
  return false;
}

// Identifier-like text (letters, digits, '_', '-', '.', '/', not starting with a
// digit, '-' or '.') reads back as the same string in block and flow context.
bool is_plain_safe(std::string_view text) {
  if (text.empty() || is_reserved_word(text)) return false;
  const auto first = static_cast<unsigned char>(text[0]);
  if (!std::isalpha(first) && first != '_') return false;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '_' && c != '-' && c != '.' && c != '/') return false;
  }
  return true;
}

// YAML's \xHH escape of a code point below U+0100.
std::string hex_escape(unsigned code) {
  char esc[8];
  std::snprintf(esc, sizeof esc, "\\x%02x", code);
  return esc;
}

// The UTF-8 code point at text[i] that YAML reads as a line break (U+0085,
// U+2028, U+2029) or does not allow in a file (the other C1 controls U+0080 to
// U+009F, U+FFFE, U+FFFF): its escape, and the bytes it takes; else {"", 0}.
std::pair<std::string, std::size_t> unprintable_escape(std::string_view text, std::size_t i) {
  const auto at = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned b0 = at(i), b1 = at(i + 1), b2 = at(i + 2);
  if (b0 == 0xc2 && b1 >= 0x80 && b1 <= 0x9f) return {hex_escape(b1), 2};
  if (b0 == 0xe2 && b1 == 0x80 && (b2 == 0xa8 || b2 == 0xa9)) return {b2 == 0xa8 ? "\\L" : "\\P", 3};
  if (b0 == 0xef && b1 == 0xbf && (b2 == 0xbe || b2 == 0xbf)) return {b2 == 0xbe ? "\\uFFFE" : "\\uFFFF", 3};
  return {"", 0};
}

std::string double_quoted(std::string_view text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto u = static_cast<unsigned char>(c);
    if (const auto [esc, bytes] = unprintable_escape(text, i); bytes > 0) {
      out += esc;
      i += bytes - 1;
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += hex_escape(u);
    } else {
      out += c;  // other UTF-8 bytes pass through: YAML text is UTF-8
    }
  }
  return out + "\"";
}

// A plain scalar can be re-emitted inside [..] / {..} as is unless it holds a
// character that has a meaning there.
bool plain_fits_flow(const std::string& text) {
  if (text.empty()) return false;
  return text.find_first_of(",[]{}#&*!|>'\"%@`") == std::string::npos &&
         text.find(": ") == std::string::npos && text.back() != ':';
}

}  // namespace

std::string format_string(std::string_view text) {
  return is_plain_safe(text) ? std::string(text) : double_quoted(text);
}

template <class Node>
std::string flow_text(const Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      // Tag "?" marks a plain scalar, whose meaning (number, bool, string) the
      // reader resolves; a quoted one ("!") stays a string, so keep its quotes.
      // Any other tag is kept in its verbatim form, so the setting's reader can
      // refuse "!meters 2" where it wants a number instead of reading 2.
      if (node.Tag() == "?" && plain_fits_flow(node.Scalar())) return node.Scalar();
      if (node.Tag() != "?" && node.Tag() != "!" && node.Tag().find_first_of("> \t") == std::string::npos)
        return "!<" + node.Tag() + "> " + double_quoted(node.Scalar());
      return double_quoted(node.Scalar());
    case YAML::NodeType::Sequence: {
      std::string out = "[";
      for (std::size_t k = 0; k < node.size(); ++k) out += (k ? ", " : "") + flow_text(node[k]);
      return out + "]";
    }
    case YAML::NodeType::Map: {
      std::string out = "{";
      bool first = true;
      for (const auto& pair : node) {
        out += (first ? "" : ", ") + flow_text(pair.first) + ": " + flow_text(pair.second);
        first = false;
      }
      return out + "}";
    }
    default:
      return "null";
  }
}

std::string format_raw_value(const std::string& text) {
  if (text.empty() || text.find_first_of("\r\n") != std::string::npos) return double_quoted(text);
  try {
    // The text must be one value on its own: as the value of a key it gives a
    // one-entry map, and nothing of it is lost ("x # y" would drop " # y").
    const std::string line = "k: " + text;
    scan_events(line, YamlContext(""));  // before yaml-cpp, as load_document does
    const YAML::Node probe = YAML::Load(line);
    if (!probe.IsMap() || probe.size() != 1) return double_quoted(text);
    const YAML::Node value = (*probe.begin()).second;
    const char first = text.front();
    const char last = text.back();
    switch (value.Type()) {
      case YAML::NodeType::Scalar:
        if (value.Tag() == "?" ? value.Scalar() == text : (first == '"' || first == '\'') && last == first)
          return text;
        break;
      case YAML::NodeType::Sequence:
      case YAML::NodeType::Map:
        if ((first == '[' && last == ']') || (first == '{' && last == '}')) return text;
        break;
      default:
        if (text == "null" || text == "~") return text;
        break;
    }
  } catch (const YAML::Exception&) {
    // not YAML on its own: written as a string below
  } catch (const InputError&) {
    // refused by scan_events: written as a string below
  }
  return double_quoted(text);
}

template std::string flow_text(const YAML::Node&);
template std::string flow_text(const EventNode&);

}  // namespace cecbs::yaml_io
