#pragma once
// The subcommands of the `cecbs` program, each as a function that a test can
// call without a process. Each registers its options on a CLI11 app and returns
// the callback that runs it; the callback returns the process exit status.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace cecbs::tools {

using Command = std::function<int()>;

// `cecbs solve SCENARIO -o SOLUTION.yaml [--svg F] [--html F] [overrides]`:
// 0 solved, 1 not solved (the status is still written), 2 invalid input.
Command add_solve_command(CLI::App& app);

// `cecbs batch INPUTS... --seeds 1..10 -o DIR [--jobs N] [--shard K/N]`:
// 0 done, 1 interrupted (run again to resume), 2 bad arguments.
Command add_batch_command(CLI::App& app);

// `cecbs validate SCENARIO SOLUTION`: 0 valid, 1 not valid, 2 unreadable input.
Command add_validate_command(CLI::App& app);

// `cecbs render SCENARIO [SOLUTION] -o FILE.svg [--html FILE.html]`: 0 written,
// 2 unreadable input, bad options or an output that cannot be written.
Command add_render_command(CLI::App& app);

// `cecbs bound SCENARIO [--yaml]`: each agent's lower bound and their sum
// (free_space/lower_bound.hpp): 0 computed, 2 unreadable input.
Command add_bound_command(CLI::App& app);

// `cecbs generate --seed S --size W H --obstacles N --obstacle-size MIN MAX
// --agents K (--radius R | --radius-range MIN MAX) --speed V -o FILE.yaml`:
// 0 written, 2 bad options or a scenario that cannot be placed.
Command add_generate_command(CLI::App& app);

// `cecbs import MAP [AGENTS] --cell C --radius R --agents N --seed S -o FILE.yaml`
// (MovingAI, CCBS or libMultiRobotPlanning grid instances): 0 written, 2 invalid
// input or options.
Command add_import_command(CLI::App& app);

// `cecbs settings [--markdown]`: the planner settings (settings_registry.hpp),
// each with its flag, values, default, unit, the algorithms that read it and
// its meaning; --markdown prints README.md's settings table. Exit status 0.
Command add_settings_command(CLI::App& app);

// Every subcommand above on `app`, in the order `cecbs --help` lists them.
std::vector<Command> add_all_commands(CLI::App& app);

// For a first argument that is meant as a subcommand (it does not start with
// '-') but names none of `app`'s: "unknown command 'slove' (did you mean
// 'solve'?)" with the nearest name by edit distance (core/suggest.hpp), else
// the list of commands. Empty when `word` is a subcommand or an option.
std::optional<std::string> unknown_command_message(const CLI::App& app, const std::string& word);

// After a parse of `app` that failed with CLI::ExtrasError: for the first
// unexpected argument that looks like an option, "unknown option '--seed' for
// batch (did you mean '--seeds'?)" with the parsed subcommand's nearest option
// (core/suggest.hpp), else a pointer to its --help. Empty when no such argument
// is left over (a stray positional argument keeps CLI11's message).
std::optional<std::string> unexpected_option_message(const CLI::App& app);

// The version of cecbs: the VERSION of CMake's project().
std::string_view version();

}  // namespace cecbs::tools
