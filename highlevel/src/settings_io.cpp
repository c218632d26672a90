#include "cecbs/highlevel/settings_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/suggest.hpp"
#include "cecbs/core/yaml_check.hpp"

namespace cecbs {

namespace {

// A value of the wrong kind; the caller adds the entry's mark and key.
struct ValueError {
  std::string message;
};

std::string describe_node(const YAML::Node& node) {
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  if (node.IsNull()) return "nothing";
  return "'" + node.Scalar() + "'";
}

const std::string& scalar(const YAML::Node& node, const char* expected) {
  if (!node.IsScalar())
    throw ValueError{std::string("expected ") + expected + ", got " + describe_node(node)};
  return node.Scalar();
}

// A number or a boolean is a plain scalar: a quoted "5" is a string and a tagged
// !meters 2 is what its tag says, neither of which is read as the number.
const std::string& plain_scalar(const YAML::Node& node, const char* expected) {
  const std::string& text = scalar(node, expected);
  if (node.Tag() == "?") return text;
  if (node.Tag() == "!")
    throw ValueError{std::string("expected ") + expected + ", got the string \"" + text +
                     "\" (numbers and booleans are not quoted)"};
  throw ValueError{std::string("expected ") + expected + ", got '" + text + "' tagged '" + node.Tag() +
                   "' (numbers and booleans carry no tag)"};
}

// YAML 1.2 core schema floats (.inf, .nan in their three spellings) and decimals.
std::optional<double> to_double(std::string_view text) {
  static constexpr std::array<std::string_view, 3> kInf{".inf", ".Inf", ".INF"};
  static constexpr std::array<std::string_view, 3> kNan{".nan", ".NaN", ".NAN"};
  std::string_view body = text;
  double sign = 1.0;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    sign = body.front() == '-' ? -1.0 : 1.0;
    body.remove_prefix(1);
  }
  if (std::find(kInf.begin(), kInf.end(), body) != kInf.end())
    return sign * std::numeric_limits<double>::infinity();
  // NaN is passed on: the structs' validate() names the field that must be finite.
  if (std::find(kNan.begin(), kNan.end(), body) != kNan.end())
    return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  // from_chars takes no leading '+'; the sign was split off above.
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
  if (body.empty() || ec != std::errc() || end != body.data() + body.size()) return std::nullopt;
  return sign * value;
}

double read_double(const YAML::Node& node) {
  const std::string& text = plain_scalar(node, "a number");
  const auto value = to_double(text);
  if (!value) throw ValueError{"expected a number, got '" + text + "'"};
  return *value;
}

// `auto` (nullopt) or a number.
std::optional<double> read_auto_or_double(const YAML::Node& node) {
  const std::string& text = scalar(node, "auto or a number");
  if (text == "auto") return std::nullopt;
  plain_scalar(node, "auto or a number");
  const auto value = to_double(text);
  if (!value) throw ValueError{"expected auto or a number, got '" + text + "'"};
  return value;
}

std::uint64_t read_count(const YAML::Node& node) {
  const std::string& text = plain_scalar(node, "a non-negative integer");
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw ValueError{"expected a non-negative integer, got '" + text + "'"};
  return value;
}

int read_int(const YAML::Node& node) {
  const std::string& text = plain_scalar(node, "an integer");
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw ValueError{"expected an integer, got '" + text + "'"};
  return value;
}

bool read_bool(const YAML::Node& node) {
  const std::string& text = plain_scalar(node, "true or false");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  throw ValueError{"expected true or false, got '" + text + "'"};
}

std::optional<bool> read_auto_or_bool(const YAML::Node& node) {
  const std::string& text = scalar(node, "auto, true or false");
  if (text == "auto") return std::nullopt;
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  throw ValueError{"expected auto, true or false, got '" + text + "'"};
}

template <typename E, std::size_t N>
E read_choice(const YAML::Node& node, const std::array<std::pair<std::string_view, E>, N>& choices) {
  std::string expected;
  for (const auto& [name, value] : choices) expected += (expected.empty() ? "" : " or ") + std::string(name);
  const std::string& text = scalar(node, expected.c_str());
  for (const auto& [name, value] : choices)
    if (name == text) return value;
  throw ValueError{"expected " + expected + ", got '" + text + "'"};
}

std::vector<double> read_list(const YAML::Node& node);

// `auto` (nullopt) or a list of numbers.
std::optional<std::vector<double>> read_auto_or_list(const YAML::Node& node) {
  if (node.IsScalar() && node.Scalar() == "auto") return std::nullopt;
  return read_list(node);
}

std::vector<double> read_list(const YAML::Node& node) {
  if (!node.IsSequence()) throw ValueError{"expected a list of numbers, got " + describe_node(node)};
  std::vector<double> out;
  for (const YAML::Node& item : node) {
    if (!item.IsScalar())
      throw ValueError{"expected a list of numbers, got " + describe_node(item) + " in it"};
    const auto value = to_double(plain_scalar(item, "a number in the list"));
    if (!value) throw ValueError{"expected a list of numbers, got '" + item.Scalar() + "' in it"};
    out.push_back(*value);
  }
  return out;
}

constexpr std::array<std::pair<std::string_view, AtGoal>, 2> kAtGoal{
    {{"park", AtGoal::Park}, {"vanish", AtGoal::Vanish}}};
constexpr std::array<std::pair<std::string_view, Waiting>, 2> kWaiting{
    {{"allowed", Waiting::Allowed}, {"never", Waiting::Never}}};
constexpr std::array<std::pair<std::string_view, SplineFit>, 2> kFit{
    {{"control_points", SplineFit::ControlPoints}, {"smoothing", SplineFit::Smoothing}}};
constexpr std::array<std::pair<std::string_view, KnotPlacement>, 2> kKnots{
    {{"uniform", KnotPlacement::Uniform}, {"chord_length", KnotPlacement::ChordLength}}};

template <typename E, std::size_t N>
std::string choice_name(E value, const std::array<std::pair<std::string_view, E>, N>& choices) {
  for (const auto& [name, v] : choices)
    if (v == value) return std::string(name);
  throw std::logic_error("settings_to_pairs: enum value without a name");
}

// Shortest text that reads back as the same double (std::to_chars), in YAML's spelling of infinity.
std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return ".nan";
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc()) throw std::logic_error("settings_to_pairs: cannot format a number");
  return std::string(buf.data(), end);
}

std::string auto_or_number(const std::optional<double>& v) {
  return v ? number_text(*v) : "auto";
}

std::string bool_text(bool b) {
  return b ? "true" : "false";
}

std::string list_text(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t k = 0; k < values.size(); ++k) out += (k ? ", " : "") + number_text(values[k]);
  return out + "]";
}

struct KeySpec {
  const char* key;
  std::function<void(SolverSettings&, const YAML::Node&)> read;
  std::function<std::string(const SolverSettings&)> write;
};

const std::vector<KeySpec>& key_specs() {
  using S = SolverSettings;
  using N = YAML::Node;
  auto count = [](std::uint64_t v) { return std::to_string(v); };
  static const std::vector<KeySpec> specs{
      {"seed", [](S& s, const N& n) { s.high.seed = read_count(n); },
       [=](const S& s) { return count(s.high.seed); }},
      {"time_limit", [](S& s, const N& n) { s.high.time_limit_s = read_double(n); },
       [](const S& s) { return number_text(s.high.time_limit_s); }},
      {"node_limit", [](S& s, const N& n) { s.high.node_limit = read_count(n); },
       [=](const S& s) { return count(s.high.node_limit); }},
      {"unsafe_margin", [](S& s, const N& n) { s.high.unsafe_margin = read_auto_or_double(n); },
       [](const S& s) { return auto_or_number(s.high.unsafe_margin); }},
      {"at_goal", [](S& s, const N& n) { s.high.at_goal = read_choice(n, kAtGoal); },
       [](const S& s) { return choice_name(s.high.at_goal, kAtGoal); }},
      {"relax_on_failure", [](S& s, const N& n) { s.high.relax_on_failure = read_bool(n); },
       [](const S& s) { return bool_text(s.high.relax_on_failure); }},
      {"suboptimality", [](S& s, const N& n) { s.high.suboptimality = read_double(n); },
       [](const S& s) { return number_text(s.high.suboptimality); }},
      {"conflict_avoidance", [](S& s, const N& n) { s.high.conflict_avoidance = read_auto_or_double(n); },
       [](const S& s) { return auto_or_number(s.high.conflict_avoidance); }},
      {"threads", [](S& s, const N& n) { s.high.threads = read_int(n); },
       [](const S& s) { return std::to_string(s.high.threads); }},
      {"anytime", [](S& s, const N& n) { s.lns.anytime = read_bool(n); },
       [](const S& s) { return bool_text(s.lns.anytime); }},
      {"polish", [](S& s, const N& n) { s.lns.polish = read_auto_or_bool(n); },
       [](const S& s) { return s.lns.polish ? bool_text(*s.lns.polish) : std::string("auto"); }},
      {"lns_neighbourhood", [](S& s, const N& n) { s.lns.neighbourhood = read_count(n); },
       [=](const S& s) { return count(s.lns.neighbourhood); }},
      {"lns_iterations", [](S& s, const N& n) { s.lns.iterations = read_count(n); },
       [=](const S& s) { return count(s.lns.iterations); }},
      // One key for the two flags: the high level asks the low level for the trees it keeps.
      {"keep_tree", [](S& s, const N& n) { s.high.keep_tree = s.low.keep_tree = read_bool(n); },
       [](const S& s) { return bool_text(s.high.keep_tree || s.low.keep_tree); }},
      {"waiting", [](S& s, const N& n) { s.low.waiting = read_choice(n, kWaiting); },
       [](const S& s) { return choice_name(s.low.waiting, kWaiting); }},
      {"eta_max", [](S& s, const N& n) { s.low.eta_max = read_count(n); },
       [=](const S& s) { return count(s.low.eta_max); }},
      {"eta_min", [](S& s, const N& n) { s.low.eta_min = read_count(n); },
       [=](const S& s) { return count(s.low.eta_min); }},
      {"eta_step", [](S& s, const N& n) { s.low.eta_step = read_double(n); },
       [](const S& s) { return number_text(s.low.eta_step); }},
      {"max_replans", [](S& s, const N& n) { s.low.max_replans = read_count(n); },
       [=](const S& s) { return count(s.low.max_replans); }},
      {"eta_cap", [](S& s, const N& n) { s.low.eta_cap = read_count(n); },
       [=](const S& s) { return count(s.low.eta_cap); }},
      {"step", [](S& s, const N& n) { s.low.step = read_auto_or_double(n); },
       [](const S& s) { return auto_or_number(s.low.step); }},
      {"goal_bias", [](S& s, const N& n) { s.low.goal_bias = read_double(n); },
       [](const S& s) { return number_text(s.low.goal_bias); }},
      {"guide", [](S& s, const N& n) { s.low.guide = read_bool(n); },
       [](const S& s) { return bool_text(s.low.guide); }},
      {"guide_bias", [](S& s, const N& n) { s.low.guide_bias = read_double(n); },
       [](const S& s) { return number_text(s.low.guide_bias); }},
      {"gamma", [](S& s, const N& n) { s.low.gamma = read_double(n); },
       [](const S& s) { return number_text(s.low.gamma); }},
      {"radius_cap", [](S& s, const N& n) { s.low.radius_cap = read_auto_or_double(n); },
       [](const S& s) { return auto_or_number(s.low.radius_cap); }},
      {"min_angle", [](S& s, const N& n) { s.low.min_angle_deg = read_double(n); },
       [](const S& s) { return number_text(s.low.min_angle_deg); }},
      {"shortcut_tries", [](S& s, const N& n) { s.low.shortcut_tries = read_count(n); },
       [=](const S& s) { return count(s.low.shortcut_tries); }},
      {"corner_cut_passes", [](S& s, const N& n) { s.low.corner_cut_passes = read_count(n); },
       [=](const S& s) { return count(s.low.corner_cut_passes); }},
      {"safety_margin", [](S& s, const N& n) { s.low.safety_margin = read_auto_or_double(n); },
       [](const S& s) { return auto_or_number(s.low.safety_margin); }},
      {"smoothing_clearance", [](S& s, const N& n) { s.low.smoothing_clearance = read_auto_or_double(n); },
       [](const S& s) { return auto_or_number(s.low.smoothing_clearance); }},
      {"accept_raw_fallback", [](S& s, const N& n) { s.low.accept_raw_fallback = read_bool(n); },
       [](const S& s) { return bool_text(s.low.accept_raw_fallback); }},
      {"spline_degree", [](S& s, const N& n) { s.smoothing.degree = read_int(n); },
       [](const S& s) { return std::to_string(s.smoothing.degree); }},
      {"fit", [](S& s, const N& n) { s.smoothing.fit = read_choice(n, kFit); },
       [](const S& s) { return choice_name(s.smoothing.fit, kFit); }},
      {"knots", [](S& s, const N& n) { s.smoothing.knots = read_choice(n, kKnots); },
       [](const S& s) { return choice_name(s.smoothing.knots, kKnots); }},
      {"s_schedule", [](S& s, const N& n) { s.smoothing.s_schedule = read_auto_or_list(n); },
       [](const S& s) { return s.smoothing.s_schedule ? list_text(*s.smoothing.s_schedule) : "auto"; }},
      {"samples_per_unit", [](S& s, const N& n) { s.smoothing.samples_per_unit = read_auto_or_double(n); },
       [](const S& s) { return auto_or_number(s.smoothing.samples_per_unit); }},
  };
  return specs;
}

// The mark for a validate() failure: the entry whose key the message quotes, else the block's first entry.
std::pair<SourceMark, std::string> mark_for(const Scenario& scenario, const std::string& message) {
  for (const KeySpec& spec : key_specs()) {
    const auto it = scenario.planner.find(spec.key);
    if (it != scenario.planner.end() && message.find("'" + std::string(spec.key) + "'") != std::string::npos)
      return {it->second.mark, "planner." + std::string(spec.key)};
  }
  SourceMark first{scenario.source, 0, 0};
  bool found = false;
  for (const auto& [key, raw] : scenario.planner) {
    const bool earlier =
        raw.mark.line < first.line || (raw.mark.line == first.line && raw.mark.column < first.column);
    if (!found || earlier) first = raw.mark;
    found = true;
  }
  return {first, "planner"};
}

}  // namespace

const std::vector<std::string>& planner_setting_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (const KeySpec& spec : key_specs()) out.emplace_back(spec.key);
    return out;
  }();
  return keys;
}

void apply_planner_setting(SolverSettings& settings, const std::string& key, const RawSetting& value) {
  const auto& specs = key_specs();
  const auto spec = std::find_if(specs.begin(), specs.end(), [&](const KeySpec& s) { return key == s.key; });
  if (spec == specs.end()) {
    std::string message = "unknown planner setting '" + key + "'";
    if (const auto near = suggest_nearest(key, planner_setting_keys())) {
      message += " (did you mean '" + *near + "'?)";
    } else {
      message += " (expected one of: ";
      for (std::size_t k = 0; k < planner_setting_keys().size(); ++k)
        message += (k ? ", " : "") + planner_setting_keys()[k];
      message += ")";
    }
    throw InputError(value.mark, "planner", message);
  }
  YAML::Node node;
  try {
    check_yaml_text(value.yaml, "");
    node = YAML::Load(value.yaml);
  } catch (const InputError& e) {
    throw InputError(value.mark, "planner." + key, "malformed value '" + value.yaml + "': " + e.message());
  } catch (const YAML::Exception& e) {
    throw InputError(value.mark, "planner." + key, "malformed value '" + value.yaml + "': " + e.msg);
  }
  try {
    spec->read(settings, node);
  } catch (const ValueError& e) {
    throw InputError(value.mark, "planner." + key, e.message);
  }
}

SolverSettings settings_from_scenario(const Scenario& scenario) {
  SolverSettings settings;
  for (const auto& [key, raw] : scenario.planner) apply_planner_setting(settings, key, raw);
  try {
    settings.validate();
  } catch (const std::invalid_argument& e) {
    const auto [mark, field] = mark_for(scenario, e.what());
    throw InputError(mark, field, e.what());
  }
  return settings;
}

std::vector<std::pair<std::string, std::string>> settings_to_pairs(const SolverSettings& settings) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const KeySpec& spec : key_specs()) out.emplace_back(spec.key, spec.write(settings));
  return out;
}

}  // namespace cecbs
