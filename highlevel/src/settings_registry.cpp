// The settings registry (settings_registry.hpp): the declarations, and their
// YAML readers and writers.
#include "cecbs/highlevel/settings_registry.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/number_text.hpp"
#include "cecbs/core/suggest.hpp"
#include "cecbs/formats/yaml_check.hpp"
#include "cecbs/highlevel/solve.hpp"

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
  if (ec == std::errc::result_out_of_range && text.find_first_not_of("0123456789") == std::string::npos)
    throw ValueError{"expected a non-negative integer of at most " +
                     std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" + text + "'"};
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

// The recorded settings spell infinity as YAML does; integral values stay integers ("5").
std::string number_text(double v) {
  return shortest_number(v, NonFinite::Yaml);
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

constexpr std::array<std::pair<std::string_view, PriorityOrder>, 3> kOrder{
    {{"shortest_first", PriorityOrder::ShortestFirst},
     {"longest_first", PriorityOrder::LongestFirst},
     {"scenario", PriorityOrder::Scenario}}};
constexpr std::array<std::pair<std::string_view, PriorityRestart>, 2> kRestart{
    {{"failed_first", PriorityRestart::FailedFirst}, {"random", PriorityRestart::Random}}};

using S = SolverSettings;

// One declaration: what users see of a setting, and how its YAML text is read and written.
struct Spec {
  SettingInfo info;
  std::function<void(S&, const YAML::Node&)> read;
  std::function<std::string(const S&)> write;
};

// The YAML type, reader and writer of each field type.
template <typename T>
struct Codec;
template <>
struct Codec<std::uint64_t> {
  static constexpr SettingType type = SettingType::Count;
  static std::uint64_t read(const YAML::Node& n) { return read_count(n); }
  static std::string write(std::uint64_t v) { return std::to_string(v); }
};
template <>
struct Codec<int> {
  static constexpr SettingType type = SettingType::Integer;
  static int read(const YAML::Node& n) { return read_int(n); }
  static std::string write(int v) { return std::to_string(v); }
};
template <>
struct Codec<double> {
  static constexpr SettingType type = SettingType::Number;
  static double read(const YAML::Node& n) { return read_double(n); }
  static std::string write(double v) { return number_text(v); }
};
template <>
struct Codec<bool> {
  static constexpr SettingType type = SettingType::Boolean;
  static bool read(const YAML::Node& n) { return read_bool(n); }
  static std::string write(bool v) { return bool_text(v); }
};
template <>
struct Codec<std::optional<double>> {
  static constexpr SettingType type = SettingType::NumberOrAuto;
  static std::optional<double> read(const YAML::Node& n) { return read_auto_or_double(n); }
  static std::string write(const std::optional<double>& v) { return auto_or_number(v); }
};
template <>
struct Codec<std::optional<bool>> {
  static constexpr SettingType type = SettingType::BooleanOrAuto;
  static std::optional<bool> read(const YAML::Node& n) { return read_auto_or_bool(n); }
  static std::string write(const std::optional<bool>& v) { return v ? bool_text(*v) : std::string("auto"); }
};
template <>
struct Codec<std::optional<std::vector<double>>> {
  static constexpr SettingType type = SettingType::NumbersOrAuto;
  static std::optional<std::vector<double>> read(const YAML::Node& n) { return read_auto_or_list(n); }
  static std::string write(const std::optional<std::vector<double>>& v) {
    return v ? list_text(*v) : std::string("auto");
  }
};

// Where a setting is documented beside its value: the part, unit, range and help text.
struct Doc {
  SettingPart part;
  const char* unit;
  const char* range;
  const char* help;
};

// A field of a settings struct; `field` maps the settings to it.
template <typename Field>
Spec field(const char* key, Doc doc, Field field) {
  using T = std::remove_cvref_t<decltype(field(std::declval<S&>()))>;
  using C = Codec<std::conditional_t<std::is_same_v<T, std::size_t>, std::uint64_t, T>>;
  Spec spec;
  spec.info = {key, C::type, doc.part, doc.unit, doc.range, doc.help, {}, "", false};
  spec.read = [field](S& s, const YAML::Node& n) { field(s) = C::read(n); };
  spec.write = [field](const S& s) { return C::write(field(const_cast<S&>(s))); };
  return spec;
}

// An enumeration field, by the names of its values.
template <typename E, std::size_t N, typename Field>
Spec choice(const char* key, Doc doc, const std::array<std::pair<std::string_view, E>, N>& names,
            Field field) {
  Spec spec;
  spec.info = {key, SettingType::Choice, doc.part, doc.unit, doc.range, doc.help, {}, "", false};
  for (const auto& [name, value] : names) spec.info.choices.emplace_back(name);
  spec.read = [field, &names](S& s, const YAML::Node& n) { field(s) = read_choice(n, names); };
  spec.write = [field, &names](const S& s) { return choice_name(field(const_cast<S&>(s)), names); };
  return spec;
}

Spec per_run(Spec spec) {
  spec.info.per_run = true;
  return spec;
}

// The algorithm: one of the algorithm registry's names.
Spec algorithm_spec() {
  Spec spec;
  spec.info = {"algorithm",
               SettingType::Choice,
               SettingPart::Search,
               "",
               "",
               "the algorithm: auto (CE-CBS for a share of the time limit, then prioritized planning and "
               "LNS), CE-CBS's constraint tree, prioritized planning (for many agents), or the discrete "
               "grid CBS baseline",
               {},
               "",
               false};
  for (const AlgorithmInfo& a : algorithms()) spec.info.choices.push_back(a.name);
  spec.read = [choices = spec.info.choices](S& s, const YAML::Node& n) {
    std::string expected;
    for (const std::string& c : choices) expected += (expected.empty() ? "" : " or ") + c;
    const std::string& text = scalar(n, expected.c_str());
    if (std::find(choices.begin(), choices.end(), text) == choices.end())
      throw ValueError{"expected " + expected + ", got '" + text + "'"};
    s.algorithm = text;
  };
  spec.write = [](const S& s) { return s.algorithm; };
  return spec;
}

constexpr auto kSearch = SettingPart::Search;
constexpr auto kLow = SettingPart::Continuous;
constexpr auto kImprove = SettingPart::Improvement;
constexpr auto kTree = SettingPart::Tree;
constexpr auto kPriority = SettingPart::Priority;
constexpr auto kGrid = SettingPart::Grid;
constexpr auto kThreads = SettingPart::Threads;

// Every setting, in the order solutions record them. The defaults are the
// structs' (solver_settings.hpp and the modules' settings headers, which give
// the reasons for them).
std::vector<Spec> declare() {
  std::vector<Spec> v;
  v.push_back(algorithm_spec());
  v.push_back(per_run(field(
      "seed", {kLow, "", "", "the only source of randomness: same seed and settings, same plan"},
      [](S & s) -> auto& { return s.high.seed; })));
  v.push_back(field(
      "time_limit",
      {kSearch, "s", "> 0 (.inf = none)",
       "wall clock for the whole solve (in `solve` and `batch` counted from before the scenario is "
       "read); the lower bound is left out once it is used up"},
      [](S & s) -> auto& { return s.high.time_limit_s; }));
  v.push_back(field(
      "node_limit",
      {kSearch, "nodes", ">= 1",
       "constraint-tree nodes expanded (split into children), or priority orders tried (pp)"},
      [](S & s) -> auto& { return s.high.node_limit; }));
  v.push_back(choice(
      "at_goal", {kSearch, "", "", "agents stay at their goals (park) or leave the map on arrival (vanish)"},
      kAtGoal, [](S & s) -> auto& { return s.high.at_goal; }));
  v.push_back(field(
      "unsafe_margin",
      {kTree, "time units", ">= 0",
       "time by which a conflict's interval is widened in the constraint it creates (auto: r / v "
       "of the constrained agent)"},
      [](S & s) -> auto& { return s.high.unsafe_margin; }));
  v.push_back(field(
      "relax_on_failure",
      {kTree, "", "",
       "a child whose agent cannot keep clear of the other's whole body is retried once with a "
       "relaxed constraint (step half-way off its old path) before it is dropped"},
      [](S & s) -> auto& { return s.high.relax_on_failure; }));
  v.push_back(field(
      "suboptimality",
      {kTree, "", ">= 1",
       "focal search bound W: expand the open node with the fewest conflicting pairs among those "
       "costing at most W x the lowest open bound (1 = best-first)"},
      [](S & s) -> auto& { return s.high.suboptimality; }));
  v.push_back(field(
      "conflict_avoidance",
      {kTree, "", "0 to suboptimality - 1",
       "E: a replanned agent whose plan conflicts with another's is planned again against every "
       "other agent, and that plan is kept if it costs at most (1 + E) x as much (auto: W - 1)"},
      [](S & s) -> auto& { return s.high.conflict_avoidance; }));
  v.push_back(per_run(field(
      "threads",
      {kThreads, "", "1 or 2",
       "the two children of a node, or two agents of a `pp_batch`, planned on two threads (the same result)"},
      [](S & s) -> auto& { return s.high.threads; })));
  v.push_back(field(
      "anytime",
      {kImprove, "", "",
       "improve the first plan by large neighbourhood search until the time limit or "
       "`lns_iterations`"},
      [](S & s) -> auto& { return s.lns.anytime; }));
  v.push_back(field(
      "polish",
      {kImprove, "", "",
       "replan each agent delayed by over 0.5 % once against the others' plans, keeping the "
       "cheaper plan (auto: true for cecbs, false for pp)"},
      [](S & s) -> auto& { return s.lns.polish; }));
  v.push_back(field(
      "lns_neighbourhood",
      {kImprove, "agents", ">= 1", "agents replanned per LNS iteration (at most the agent count - 1)"},
      [](S & s) -> auto& { return s.lns.neighbourhood; }));
  v.push_back(field(
      "lns_iterations",
      {kImprove, "iterations", "",
       "LNS iterations before stopping (0 = until the time limit, which must then be finite)"},
      [](S & s) -> auto& { return s.lns.iterations; }));
  v.push_back(choice(
      "pp_order",
      {kPriority, "", "",
       "the first priority order: by shortest-path time, shortest or longest first, or the "
       "scenario's order"},
      kOrder, [](S & s) -> auto& { return s.pp.order; }));
  v.push_back(choice(
      "pp_restart",
      {kPriority, "", "",
       "the next order when an agent finds no plan: that agent lifted over the earlier agents "
       "that block it, or a random order"},
      kRestart, [](S & s) -> auto& { return s.pp.restart; }));
  v.push_back(field(
      "pp_batch",
      {kPriority, "agents", ">= 1",
       "agents planned at once against the same earlier plans (on two threads with `threads` 2); "
       "one that meets an earlier one of its batch is planned again (the same result on 1 and 2 "
       "threads)"},
      [](S & s) -> auto& { return s.pp.batch; }));
  v.push_back(per_run(field(
      "keep_tree", {kLow, "", "", "keep the final RRT* trees (for `--tree` pictures)"},
      [](S & s) -> auto& { return s.low.keep_tree; })));
  v.push_back(choice(
      "waiting",
      {kLow, "", "",
       "allowed: an agent may stand still, the objective is the sum of arrival times; never: "
       "agents always move at their speed (the CE-CBS paper), the objective is the sum of "
       "lengths"},
      kWaiting, [](S & s) -> auto& { return s.low.waiting; }));
  v.push_back(field(
      "eta_max", {kLow, "RRT* nodes", ">= 2", "RRT* node budget"},
      [](S & s) -> auto& { return s.low.eta_max; }));
  v.push_back(field(
      "eta_min", {kLow, "RRT* nodes", "2 to eta_max", "the floor the budget shrinks to on replanning"},
      [](S & s) -> auto& { return s.low.eta_min; }));
  v.push_back(field(
      "eta_step",
      {kLow, "", "in (0, 1)",
       "the factor the budget shrinks by on replanning (a path that fails the angle repair or "
       "smoothing)"},
      [](S & s) -> auto& { return s.low.eta_step; }));
  v.push_back(field(
      "max_replans", {kLow, "replans", "", "replans at the floor before the call fails"},
      [](S & s) -> auto& { return s.low.max_replans; }));
  v.push_back(field(
      "eta_cap",
      {kLow, "RRT* nodes", "0 or >= eta_max",
       "the largest budget: when RRT* finds no path at all the budget doubles up to it (0 = 16 x "
       "eta_max)"},
      [](S & s) -> auto& { return s.low.eta_cap; }));
  v.push_back(field(
      "step", {kLow, "length units", "> 0", "RRT* steering length (auto: 4 R)"},
      [](S & s) -> auto& { return s.low.step; }));
  v.push_back(field(
      "goal_bias", {kLow, "", "in [0, 1)", "probability of sampling the goal"},
      [](S & s) -> auto& { return s.low.goal_bias; }));
  v.push_back(field(
      "guide",
      {kLow, "", "", "seed RRT* with the agent's guide, the exact shortest path of a disk covering its body"},
      [](S & s) -> auto& { return s.low.guide; }));
  v.push_back(field(
      "guide_bias",
      {kLow, "", "in [0, 1), goal_bias + guide_bias < 1", "probability of a sample near the guide"},
      [](S & s) -> auto& { return s.low.guide_bias; }));
  v.push_back(field(
      "gamma", {kLow, "", ">= 0", "RRT* neighbourhood constant (0 = from the free area)"},
      [](S & s) -> auto& { return s.low.gamma; }));
  v.push_back(field(
      "radius_cap", {kLow, "length units", "> 0", "cap of the rewiring radius (auto: 6 R)"},
      [](S & s) -> auto& { return s.low.radius_cap; }));
  v.push_back(field(
      "min_angle",
      {kLow, "degrees", "in [0, 180)", "minimum interior angle between consecutive raw segments"},
      [](S & s) -> auto& { return s.low.min_angle_deg; }));
  v.push_back(field(
      "shortcut_tries",
      {kLow, "tries", "", "random shortcut attempts after the search (0 = vertex elimination only)"},
      [](S & s) -> auto& { return s.low.shortcut_tries; }));
  v.push_back(field(
      "corner_cut_passes", {kLow, "passes", "", "passes of corner cutting after the shortcuts"},
      [](S & s) -> auto& { return s.low.corner_cut_passes; }));
  v.push_back(field(
      "safety_margin",
      {kLow, "length units", ">= 0",
       "inflation of the body against obstacles and constraints (auto: 2e-7 R)"},
      [](S & s) -> auto& { return s.low.safety_margin; }));
  v.push_back(field(
      "smoothing_clearance",
      {kLow, "length units", ">= 0",
       "clearance kept for the smoothed curves around the raw path (auto: 0.02 R)"},
      [](S & s) -> auto& { return s.low.smoothing_clearance; }));
  v.push_back(field(
      "accept_raw_fallback",
      {kLow, "", "",
       "use the (valid) raw path when no smoothing attempt validates (not for tangent-heading "
       "bodies)"},
      [](S & s) -> auto& { return s.low.accept_raw_fallback; }));
  v.push_back(field(
      "spline_degree", {kLow, "", "1 to 7", "B-spline degree"},
      [](S & s) -> auto& { return s.smoothing.degree; }));
  v.push_back(choice(
      "fit", {kLow, "", "", "the raw points as control points (the paper), or a least-squares smoothing fit"},
      kFit, [](S & s) -> auto& { return s.smoothing.fit; }));
  v.push_back(choice(
      "knots", {kLow, "", "", "placement of the interior knots"}, kKnots,
      [](S & s) -> auto& { return s.smoothing.knots; }));
  v.push_back(field(
      "s_schedule",
      {kLow, "squared length units", "values >= 0",
       "smoothing retry budgets, tried from the largest (auto: 4, 0.4, 0.04, 0.004 R^2)"},
      [](S & s) -> auto& { return s.smoothing.s_schedule; }));
  v.push_back(field(
      "samples_per_unit",
      {kLow, "points per length unit", "> 0",
       "resampling density for validation (auto: one point per 0.2 R; the schedule keeps the "
       "points within 1 / (20 samples_per_unit) of it)"},
      [](S & s) -> auto& { return s.smoothing.samples_per_unit; }));
  v.push_back(field(
      "cell", {kGrid, "length units", "> 0", "side of a grid cell"},
      [](S & s) -> auto& { return s.grid.cell; }));
  v.push_back(field(
      "inflate",
      {kGrid, "", "",
       "inflate obstacles and bounds by each agent's radius (agents are still points to each "
       "other)"},
      [](S & s) -> auto& { return s.grid.inflate; }));
  v.push_back(field(
      "cecbs_share",
      {SettingPart::Auto, "", "in (0, 1]",
       "the share of the time limit CE-CBS gets before prioritized planning takes the rest"},
      [](S & s) -> auto& { return s.automatic.cecbs_share; }));
  const S defaults;
  for (Spec& spec : v) spec.info.default_text = spec.write(defaults);
  return v;
}

const std::vector<Spec>& specs() {
  static const std::vector<Spec> all = declare();
  return all;
}

const Spec* find_spec(std::string_view key) {
  for (const Spec& spec : specs())
    if (spec.info.key == key) return &spec;
  return nullptr;
}

const std::vector<std::string>& keys() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> out;
    for (const Spec& spec : specs()) out.push_back(spec.info.key);
    return out;
  }();
  return all;
}

// The key a validate() message names ('key' in quotes), if any of ours.
std::optional<std::string> named_key(const std::string& message) {
  for (const std::string& key : keys())
    if (message.find("'" + key + "'") != std::string::npos) return key;
  return std::nullopt;
}

// Where a validate() failure of the planner block is reported: the entry whose
// key the message names, else the block's first entry.
std::pair<SourceMark, std::string> mark_for(const Scenario& scenario, const std::optional<std::string>& key) {
  if (key) {
    const auto it = scenario.planner.find(*key);
    if (it != scenario.planner.end()) return {it->second.mark, "planner." + *key};
  }
  SourceMark first{scenario.source, 0, 0};
  bool found = false;
  for (const auto& [name, raw] : scenario.planner) {
    const bool earlier =
        raw.mark.line < first.line || (raw.mark.line == first.line && raw.mark.column < first.column);
    if (!found || earlier) first = raw.mark;
    found = true;
  }
  return {first, "planner"};
}

}  // namespace

std::string SettingInfo::flag() const {
  std::string out = "--" + key;
  std::replace(out.begin(), out.end(), '_', '-');
  return out;
}

std::string type_text(SettingType type, const std::vector<std::string>& choices) {
  switch (type) {
    case SettingType::Count:
      return "whole number";
    case SettingType::Integer:
      return "integer";
    case SettingType::Number:
      return "number";
    case SettingType::Boolean:
      return "true | false";
    case SettingType::Choice: {
      std::string out;
      for (const std::string& c : choices) out += (out.empty() ? "" : " | ") + c;
      return out;
    }
    case SettingType::NumberOrAuto:
      return "auto | number";
    case SettingType::BooleanOrAuto:
      return "auto | true | false";
    case SettingType::NumbersOrAuto:
      return "auto | list of numbers";
  }
  return "";
}

const std::vector<SettingInfo>& settings_registry() {
  static const std::vector<SettingInfo> infos = [] {
    std::vector<SettingInfo> out;
    for (const Spec& spec : specs()) out.push_back(spec.info);
    return out;
  }();
  return infos;
}

const SettingInfo* find_setting(std::string_view key) {
  for (const SettingInfo& info : settings_registry())
    if (info.key == key) return &info;
  return nullptr;
}

std::string unknown_setting_message(const std::string& key) {
  std::string message = "unknown planner setting '" + key + "'";
  if (const auto near = suggest_nearest(key, keys())) return message + " (did you mean '" + *near + "'?)";
  message += " (expected one of: ";
  for (std::size_t k = 0; k < keys().size(); ++k) message += (k ? ", " : "") + keys()[k];
  return message + ")";
}

void apply_setting(SolverSettings& settings, const std::string& key, const RawSetting& value) {
  const Spec* spec = find_spec(key);
  if (!spec) throw InputError(value.mark, "planner", unknown_setting_message(key));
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

std::string setting_text_problem(const std::string& key, const std::string& text) {
  SolverSettings scratch;
  try {
    apply_setting(scratch, key, RawSetting{text, SourceMark{}});
  } catch (const InputError& e) {
    return e.message();
  }
  return "";
}

SolverSettings settings_from_scenario(const Scenario& scenario,
                                      const std::vector<SettingOverride>& overrides) {
  SolverSettings settings;
  for (const auto& [key, raw] : scenario.planner) apply_setting(settings, key, raw);
  for (const SettingOverride& o : overrides)
    apply_setting(settings, o.key, RawSetting{o.text, SourceMark{o.origin}});
  try {
    settings.validate();
  } catch (const std::invalid_argument& e) {
    const std::optional<std::string> key = named_key(e.what());
    for (auto o = overrides.rbegin(); key && o != overrides.rend(); ++o)
      if (o->key == *key) throw std::invalid_argument(o->origin + " " + o->text + ": " + e.what());
    const auto [mark, field] = mark_for(scenario, key);
    throw InputError(mark, field, e.what());
  }
  return settings;
}

std::string setting_text(const SolverSettings& settings, const std::string& key) {
  const Spec* spec = find_spec(key);
  if (!spec) throw std::invalid_argument("setting_text: no setting '" + key + "'");
  return spec->write(settings);
}

std::vector<std::pair<std::string, std::string>> settings_to_pairs(const SolverSettings& settings) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Spec& spec : specs()) out.emplace_back(spec.info.key, spec.write(settings));
  return out;
}

std::vector<std::pair<std::string, std::string>> settings_in_force(const SolverSettings& settings,
                                                                   std::size_t agents) {
  const AlgorithmInfo& info = algorithm_info(settings.algorithm);
  SolverSettings s = settings;
  // auto's stages each decide the polish for themselves (their solutions record it).
  if (!uses(info.parts, SettingPart::Auto)) s.lns.polish = s.lns.polishes(!info.polishes);
  s.lns.neighbourhood = s.lns.neighbourhood_for(agents);
  s.high.conflict_avoidance = s.high.avoidance();
  s.low.eta_cap = s.low.budget_cap();
  std::vector<std::pair<std::string, std::string>> out;
  for (const Spec& spec : specs())
    if (uses(info.parts, spec.info.part)) out.emplace_back(spec.info.key, spec.write(s));
  return out;
}

std::string settings_table_markdown() {
  std::ostringstream out;
  out << "| key | value | default | unit | read by | meaning |\n|---|---|---|---|---|---|\n";
  for (const SettingInfo& info : settings_registry()) {
    std::string value = type_text(info.type, info.choices);
    if (!info.range.empty()) value += ", " + info.range;
    // A '|' inside a cell would end it.
    for (std::size_t at = value.find('|'); at != std::string::npos; at = value.find('|', at + 2))
      value.replace(at, 1, "\\|");
    std::string readers;
    for (const AlgorithmInfo& a : algorithms())
      if (uses(a.parts, info.part)) readers += (readers.empty() ? "" : ", ") + a.name;
    out << "| `" << info.key << "` | " << value << " | `" << info.default_text << "` | " << info.unit << " | "
        << readers << " | " << info.help << " |\n";
  }
  return out.str();
}

}  // namespace cecbs
