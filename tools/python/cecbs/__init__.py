"""cecbs: multi-agent path finding in continuous 2D space (CE-CBS).

The extension ``cecbs._cecbs`` binds the C++ library: the scenario reader and
its checks, the solve path of ``cecbs solve`` (every plan called solved is
re-checked by the independent validator), the validator, the lower bound, the
generator, the solution files and the batch (``batch`` runs it on any
concurrent.futures executor). ``plot`` draws with matplotlib.

    import cecbs
    scenario = cecbs.load_scenario("data/star3.yaml")
    solution = cecbs.solve(scenario, seed=1, time_limit=30)
    assert cecbs.validate(scenario, solution)
    xyt = solution.paths["a0"]          # (n, 3) array: x, y, t
"""

from ._cecbs import (
    ConfigSummary,
    Scenario,
    Solution,
    ValidationReport,
    Violation,
    batch_csv_columns,
    bound,
    generate,
    load_scenario,
    merge_csvs,
    read_solution,
    solve,
    summarize_csv,
    summarize_rows,
    summary_table,
    validate,
    write_solution,
)
from .batch import BatchResult, batch
from .plot import plot

__all__ = [
    "BatchResult",
    "ConfigSummary",
    "Scenario",
    "Solution",
    "ValidationReport",
    "Violation",
    "batch",
    "batch_csv_columns",
    "bound",
    "generate",
    "load_scenario",
    "merge_csvs",
    "plot",
    "read_solution",
    "solve",
    "summarize_csv",
    "summarize_rows",
    "summary_table",
    "validate",
    "write_solution",
]
