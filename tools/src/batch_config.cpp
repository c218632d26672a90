#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "cecbs/tools/batch.hpp"
#include "cecbs/tools/commands.hpp"

namespace cecbs::tools {

BatchConfig parse_batch_config(const std::string& text) {
  const std::size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const std::string where = "--config '" + text + "'";
  if (colon == std::string::npos)
    throw std::invalid_argument(where + ": expected NAME:FLAGS (e.g. pp:\"--algorithm pp\")");
  if (const std::string problem = batch_config_name_problem(name); !problem.empty())
    throw std::invalid_argument(where + ": " + problem);
  BatchConfig config;
  config.name = name;
  // The flags a batch takes for its own overrides, parsed by the same options,
  // so a configuration accepts and refuses exactly what the batch does.
  // Under a `batch` subcommand, so that an unknown flag gets batch's nearest option.
  CLI::App root;
  add_setting_overrides(*root.add_subcommand("batch"), config.overrides, /*for_batch=*/true);
  try {
    root.parse("batch " + text.substr(colon + 1), /*program_name_included=*/false);
  } catch (const CLI::ExtrasError&) {
    // A setting the batch chooses per run is no option of a configuration either; say so
    // rather than suggest the nearest other option.
    for (const std::string& word : root.get_subcommand("batch")->remaining())
      for (const SettingInfo& info : settings_registry())
        if (info.per_run && (word == info.flag() || (word == "--tree" && info.key == "keep_tree")))
          throw std::invalid_argument("configuration '" + name + "': " + word +
                                      " is chosen per run by the batch (--seeds; one thread a run; no "
                                      "trees), not by a configuration");
    const auto unknown = unexpected_option_message(root);
    throw std::invalid_argument(
        "configuration '" + name +
        "': " + (unknown ? *unknown : "unexpected words in '" + text.substr(colon + 1) + "'"));
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument("configuration '" + name + "': " + e.what());
  }
  return config;
}

std::string batch_config_name_problem(const std::string& name) {
  if (name.empty()) return "the configuration's name is empty";
  if (name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") !=
      std::string::npos)
    return "configuration name '" + name + "' may hold only letters, digits, '_' and '-'";
  return "";
}

}  // namespace cecbs::tools
