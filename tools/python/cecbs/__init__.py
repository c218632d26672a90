"""cecbs: multi-agent path finding in continuous 2D space (CE-CBS).

The extension ``cecbs._cecbs`` binds the C++ library: the scenario reader and
its checks, the solve path of ``cecbs solve`` (every plan called solved is
re-checked by the independent validator), the validator, the lower bound, the
generator and the solution files. ``plot`` draws with matplotlib.

    import cecbs
    scenario = cecbs.load_scenario("data/star3.yaml")
    solution = cecbs.solve(scenario, seed=1, time_limit=30)
    assert cecbs.validate(scenario, solution)
    xyt = solution.paths["a0"]          # (n, 3) array: x, y, t
"""

from ._cecbs import (
    Scenario,
    Solution,
    ValidationReport,
    Violation,
    bound,
    generate,
    load_scenario,
    read_solution,
    solve,
    validate,
    write_solution,
)
from .plot import plot

__all__ = [
    "Scenario",
    "Solution",
    "ValidationReport",
    "Violation",
    "bound",
    "generate",
    "load_scenario",
    "plot",
    "read_solution",
    "solve",
    "validate",
    "write_solution",
]
