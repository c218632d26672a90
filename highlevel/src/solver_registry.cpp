// The algorithm registry (solver.hpp): one line per algorithm, in the order help
// texts list them. An algorithm reads the settings of the parts it names
// (settings_registry.hpp).
#include "solver.hpp"

namespace cecbs {

const std::vector<AlgorithmEntry>& algorithm_entries() {
  using P = SettingPart;
  static const std::vector<AlgorithmEntry> entries{
      {{"auto", "auto", "expansions",
        P::Search | P::Continuous | P::Improvement | P::Tree | P::Priority | P::Auto | P::Threads, true,
        true},
       make_auto_solver},
      {{"cecbs", "CE-CBS", "expansions", P::Search | P::Continuous | P::Improvement | P::Tree | P::Threads,
        true, true},
       make_cecbs_solver},
      {{"pp", "PP", "order(s)", P::Search | P::Continuous | P::Improvement | P::Priority | P::Threads, false,
        true},
       make_pp_solver},
      {{"grid-cbs", "grid CBS", "expansions", P::Search | P::Grid, false, false}, make_grid_cbs_solver},
  };
  return entries;
}

}  // namespace cecbs
