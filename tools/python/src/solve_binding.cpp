// cecbs.solve: the CLI's solve path (tools/checked_solve.hpp: every plan the
// planner calls solved is re-checked by the independent validator) with the
// GIL released, stoppable with Ctrl-C.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "bindings.hpp"
#include "cecbs/tools/checked_solve.hpp"

namespace cecbs::python {

namespace {

// How often the waiting thread looks for a pending signal: short enough
// that Ctrl-C feels immediate, long enough to cost nothing.
constexpr auto kSignalPoll = std::chrono::milliseconds(50);

// The keyword arguments as the CLI's flags: each a setting of the registry
// (settings_registry.hpp) over the scenario's `planner:` block, read by the same
// parser (an unknown key is an error with a suggestion; a string is a string,
// so eta_max="3000" is refused like a quoted number in a file).
SolverSettings settings_from(const Scenario& scenario, const py::kwargs& kwargs) {
  tools::SettingOverrides o;
  for (const auto& [k, value] : kwargs) {
    const std::string key = py::str(k);
    if (value.is_none()) continue;  // None: the scenario's setting, else the default
    o.set(key, yaml_text(value, key));
  }
  return tools::resolve_settings(scenario, o);
}

}  // namespace

// The work runs on a worker thread while this (the calling) thread, holding
// the GIL only for a moment every kSignalPoll, lets Python handle signals:
// Python runs signal handlers in the main thread only, so a solve on this
// thread with the GIL released could never see Ctrl-C. A handler that raises
// (KeyboardInterrupt) sets the solver's cancel flag; the search stops at its
// next check and the exception is raised once it has.
void run_interruptible(const std::function<void(const TerminationCondition&)>& work) {
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  const TerminationCondition stop = TerminationCondition::cancel_flag(cancel);
  std::exception_ptr failure;
  std::optional<py::error_already_set> interrupt;
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  {
    py::gil_scoped_release nogil;
    std::thread worker([&] {
      try {
        work(stop);
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard lock(mu);
      done = true;
      cv.notify_all();
    });
    std::unique_lock lock(mu);
    while (!cv.wait_for(lock, kSignalPoll, [&] { return done; })) {
      if (interrupt) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
          interrupt.emplace();  // takes the pending exception
          cancel->store(true);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupt) throw *interrupt;
  if (failure) std::rethrow_exception(failure);
}

namespace {

Solution solve(const Scenario& scenario, const py::object& seed, const py::object& time_limit,
               const py::kwargs& settings) {
  py::kwargs all = settings;
  all["seed"] = seed;
  all["time_limit"] = time_limit;
  const auto t0 = TerminationCondition::Clock::now();
  const SolverSettings resolved = settings_from(scenario, all);
  Solution out;
  run_interruptible([&](const TerminationCondition& stop) {
    out = std::move(tools::solve_checked(scenario, resolved, stop, t0).result.solution);
  });
  return out;
}

}  // namespace

void bind_solve(py::module_& m) {
  m.def("solve", &solve, py::arg("scenario"), py::kw_only(), py::arg("seed") = py::none(),
        py::arg("time_limit") = py::none(),
        "Solves the scenario as `cecbs solve` does and returns a Solution (a plan called solved has\n"
        "passed the independent validator; one that fails it has status 'error').\n"
        "seed, time_limit [s] and the other keywords are the planner settings of the scenario's\n"
        "`planner:` block (algorithm='pp', eta_max=..., waiting='never', suboptimality=1.5, ...;\n"
        "`cecbs settings` lists them), over its entries; None leaves a setting alone. A bad key or\n"
        "value raises ValueError with the CLI's message. The GIL is released while it runs; Ctrl-C\n"
        "stops the search and raises KeyboardInterrupt.");
}

}  // namespace cecbs::python
