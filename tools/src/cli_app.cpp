// The program's subcommands in one place (commands.hpp), so that `main` and
// the tests build the same application, and the answer to a mistyped one.

#include <CLI/CLI.hpp>

#include "cecbs/core/suggest.hpp"
#include "cecbs/tools/commands.hpp"

namespace cecbs::tools {

std::vector<Command> add_all_commands(CLI::App& app) {
  return {add_solve_command(app),  add_batch_command(app),   add_validate_command(app),
          add_render_command(app), add_bound_command(app),   add_generate_command(app),
          add_import_command(app), add_settings_command(app)};
}

std::optional<std::string> unknown_command_message(const CLI::App& app, const std::string& word) {
  if (word.empty() || word[0] == '-') return std::nullopt;
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->check_name(word)) return std::nullopt;
    names.push_back(sub->get_name());
  }
  std::string message = "unknown command '" + word + "'";
  if (const std::optional<std::string> near = suggest_nearest(word, names))
    return message + " (did you mean '" + *near + "'?)";
  message += " (commands: ";
  for (std::size_t k = 0; k < names.size(); ++k) message += (k ? ", " : "") + names[k];
  return message + ")";
}

std::optional<std::string> unexpected_option_message(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {  // the one that was parsed
    std::vector<std::string> names;
    for (const CLI::Option* o : sub->get_options()) {
      for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
      for (const std::string& n : o->get_snames()) names.push_back("-" + n);
    }
    for (const std::string& arg : sub->remaining()) {
      if (arg.size() < 2 || arg[0] != '-') continue;
      const std::string word = arg.substr(0, arg.find('='));
      const std::string message = "unknown option '" + word + "' for " + sub->get_name();
      if (const std::optional<std::string> near = suggest_nearest(word, names))
        return message + " (did you mean '" + *near + "'?)";
      return message + " (cecbs " + sub->get_name() + " --help lists them)";
    }
  }
  return std::nullopt;
}

std::string_view version() {
  return CECBS_VERSION_STRING;
}

}  // namespace cecbs::tools
