"""cecbs.batch: the runs of ``cecbs batch`` on any concurrent.futures executor.

The C++ batch does the work (cecbs._cecbs): the plan and its checks before any
run (names, outputs, the CSV's columns and recorded settings, no overwrite),
each run (read, solve, the validator's check of a plan called solved) into its
CSV row and solution text, and the recorder that writes the solution, appends
its row and renames the solution into place. This module only hands the runs
to an executor: each run is a plain dict, so a process pool or a Dask cluster
can pickle it, and the workers send back text, so only this process writes.
"""

import concurrent.futures
import errno
import glob
import os
import sys
import time

from . import _cecbs


class BatchResult:
    """What a batch did: the counts of ``cecbs batch``'s last line and its summary.

    ``summaries`` is one ConfigSummary per configuration over this shard's rows,
    recorded before or run now, in the order of the configurations; ``table()``
    is the table ``cecbs batch`` prints (``markdown=True``: as Markdown);
    ``invalid_reasons`` why scenarios could not be read, each once.
    """

    def __init__(self, total, skipped, run, solved, invalid, invalid_reasons, summaries, csv):
        self.total = total
        self.skipped = skipped
        self.run = run
        self.solved = solved
        self.invalid = invalid
        self.invalid_reasons = invalid_reasons
        self.summaries = summaries
        self.csv = csv

    def table(self, markdown=False):
        return _cecbs.summary_table(self.summaries, markdown)

    def __str__(self):
        return self.table()

    def __repr__(self):
        return (f"<BatchResult {self.total} runs, {self.skipped} already in the CSV, {self.run} run now "
                f"({self.solved} solved, {self.invalid} invalid input)>")


def run_item(item):
    """Makes one run of a batch (a dict of the plan) and returns its row and solution text.

    Module level, so that executors pickle it by name; a worker needs ``cecbs``
    importable and the scenario file at the same path.
    """
    return _cecbs._batch_run_row(item)


def _require_scenarios(scenarios):
    for path in scenarios:
        if not os.path.exists(path) and not glob.has_magic(path):
            raise FileNotFoundError(errno.ENOENT, "no such scenario file or folder", path)


def _configs_of(configs):
    if configs is None:
        return None
    if not isinstance(configs, dict):
        raise TypeError(f"configs must be a dict of name -> settings dict, not {type(configs).__name__}")
    out = []
    for name, settings in configs.items():
        if not isinstance(name, str):
            raise TypeError(f"configuration name {name!r} is not a string")
        if settings is None:
            settings = {}
        if not isinstance(settings, dict):
            raise TypeError(f"configuration '{name}': settings must be a dict, not {type(settings).__name__}")
        out.append((name, settings))
    if not out:
        raise ValueError("configs is empty: give None for one configuration, default")
    return out


def _seeds_of(seeds):
    if isinstance(seeds, str):
        return _cecbs.parse_seeds(seeds)
    if isinstance(seeds, int):
        seeds = [seeds]
    out = []
    for s in seeds:
        if isinstance(s, bool) or not isinstance(s, int) or s < 0:
            raise ValueError(f"bad seed {s!r}: a seed is a non-negative integer")
        out.append(s)
    if not out:
        raise ValueError("no seeds")
    return out


def batch(scenarios, seeds=(1,), configs=None, executor=None, output="batch_out", csv=None, shard=None,
          quiet=False, **settings):
    """Runs every scenario x configuration x seed as ``cecbs batch`` does, with the same CSV and files.

    scenarios: files, folders (their *.yaml) or glob patterns; seeds: a list of
    seeds or ``"1..10"``; settings: the planner settings, as ``cecbs.solve``
    takes them, for every run; configs: a dict name -> settings over those (None:
    one configuration, ``default``); output: the folder of the solutions; csv:
    the CSV (default ``output/results.csv``), resumed when it exists (its
    recorded runs are not run again); shard: ``"K/N"``, the K-th of N slices.
    executor: a concurrent.futures.Executor (thread or process pool,
    ``distributed.Client(...).get_executor()``) or a ``distributed.Client``;
    None runs in this process, one run after another. Only this process writes
    files. Prints the counts and the summary table on stderr (not with quiet)
    and returns a BatchResult. A missing scenario raises FileNotFoundError;
    bad settings, configuration names or outputs raise ValueError before any run.
    """
    if isinstance(scenarios, (str, os.PathLike)):
        scenarios = [scenarios]
    scenarios = [os.fspath(s) for s in scenarios]
    _require_scenarios(scenarios)
    shard_index, shard_count = _cecbs.parse_shard(shard) if shard is not None else (1, 1)
    plan = _cecbs._batch_plan(scenarios, _seeds_of(seeds), os.fspath(output), os.fspath(csv) if csv else "",
                              settings, _configs_of(configs), shard_index, shard_count)
    todo = plan.todo
    recorder = _cecbs._BatchRecorder(plan.out_dir, plan.csv)
    made = []
    invalid = {}  # (scenario, reason): each reason once, in the order of the scenarios
    invalid_runs = 0
    solved = 0
    start = time.monotonic()

    def record(item, result):
        nonlocal solved, invalid_runs
        if result["status"] == "invalid_input":
            invalid_runs += 1
            invalid.setdefault((item["scenario"], result["message"]), None)
        if result["row"] is None:
            return  # cancelled: not recorded
        recorder.record(item["solution"], result["solution"], result["row"])
        made.append(result["row"])
        solved += result["status"] == "solved"
        if not quiet:
            elapsed = time.monotonic() - start
            left = elapsed / len(made) * (len(todo) - len(made))
            print(f"[{len(made)}/{len(todo)}] solved {solved}, elapsed {elapsed:.1f} s, about {left:.1f} s left",
                  file=sys.stderr)

    if executor is None:
        for item in todo:
            record(item, run_item(item))
    else:
        if hasattr(executor, "get_executor"):  # a distributed.Client
            executor = executor.get_executor()
        futures = {executor.submit(run_item, item): item for item in todo}
        try:
            for future in concurrent.futures.as_completed(futures):
                record(futures[future], future.result())
        finally:
            for future in futures:
                future.cancel()

    summaries = _cecbs.summarize_rows(_cecbs.batch_csv_columns(), plan.rows(made))
    reasons = [message for _, message in sorted(invalid)]
    result = BatchResult(plan.total, plan.total - len(todo), len(made), solved, invalid_runs,
                         reasons, summaries, plan.csv)
    if not quiet:
        print(f"batch: {result.total} runs in this shard, {result.skipped} already in the CSV, {result.run} run "
              f"now ({result.solved} solved, {result.invalid} invalid input)", file=sys.stderr)
        print(result.table(), end="", file=sys.stderr)
        for reason in reasons:
            print(f"error: {reason}", file=sys.stderr)
    return result
