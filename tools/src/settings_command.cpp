// `cecbs settings [--markdown]`: the settings registry (highlevel/settings_registry.hpp)
// as a list, or as the README's settings table. Exit status 0.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cecbs/highlevel/settings_registry.hpp"
#include "cecbs/highlevel/solve.hpp"
#include "cecbs/tools/commands.hpp"

namespace cecbs::tools {

namespace {

void print_list() {
  for (const SettingInfo& info : settings_registry()) {
    std::string readers;
    for (const AlgorithmInfo& a : algorithms())
      if (uses(a.parts, info.part)) readers += (readers.empty() ? "" : ", ") + a.name;
    std::cout << info.key << " (" << info.flag() << "): " << type_text(info.type, info.choices);
    if (!info.range.empty()) std::cout << ", " << info.range;
    if (!info.unit.empty()) std::cout << " [" << info.unit << "]";
    std::cout << "; default " << info.default_text << "; read by " << readers << "\n    " << info.help
              << "\n";
  }
}

}  // namespace

Command add_settings_command(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "settings", "List the planner settings: key, flag, values, default, unit, the algorithms that read it");
  sub->add_flag("--markdown", *markdown, "Print README.md's settings table instead");
  return [sub, markdown]() -> int {
    if (!sub->parsed()) return -1;
    if (*markdown)
      std::cout << settings_table_markdown();
    else
      print_list();
    return 0;
  };
}

}  // namespace cecbs::tools
