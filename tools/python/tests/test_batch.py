"""cecbs.batch: the CLI's batch on an executor - the same CSV rows and files, resumable."""

import concurrent.futures
import csv
import statistics
import subprocess

import pytest

import cecbs

TIMING = {"runtime_s", "first_solution_time_s", "final_solution_time_s"}
CONFIGS = {"pp": {"algorithm": "pp"}, "cbs": {"algorithm": "cecbs", "eta_max": 3000}}
CLI_CONFIGS = ["--config", "pp:--algorithm pp", "--config", "cbs:--algorithm cecbs --eta-max 3000"]


def scenes(data):
    return [str(data / "room4x4_2.yaml"), str(data / "swap_gap.yaml")]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def stable(path):
    """The rows without the columns that depend on the machine's speed, sorted."""
    header, rows = read_csv(path)
    keep = [k for k, name in enumerate(header) if name not in TIMING]
    return sorted(tuple(r[k] for k in keep) for r in rows)


def test_two_configurations_into_one_folder_match_the_cli(data, cli, tmp_path):
    mine = cecbs.batch(scenes(data), seeds=[1, 2], configs=CONFIGS, output=tmp_path / "py", time_limit=10,
                       quiet=True)
    subprocess.run([cli, "batch", *scenes(data), "--seeds", "1..2", "-q", "-o", str(tmp_path / "cli"),
                    "--time-limit", "10", *CLI_CONFIGS], check=True)
    assert (mine.total, mine.run, mine.skipped, mine.solved, mine.invalid) == (8, 8, 0, 8, 0)
    header, rows = read_csv(tmp_path / "py" / "results.csv")
    assert header == cecbs.batch_csv_columns()
    assert stable(tmp_path / "py" / "results.csv") == stable(tmp_path / "cli" / "results.csv")
    # Both configurations' files side by side, named as the CLI names them.
    files = sorted(p.name for p in (tmp_path / "py").iterdir())
    assert files == sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert "swap_gap_pp_seed1.yaml" in " ".join(files) and "swap_gap_cbs_seed2.yaml" in " ".join(files)
    assert len(files) == 9  # 8 solutions and the CSV
    for row in rows:
        solution = cecbs.read_solution(str(tmp_path / "py" / row[header.index("solution")]))
        scenario = cecbs.load_scenario(row[header.index("scenario")])
        assert solution.status == row[header.index("status")] == "solved"
        assert cecbs.validate(scenario, solution).valid


def test_resume_skips_recorded_rows_and_the_summary_is_the_csvs(data, tmp_path):
    out = tmp_path / "out"
    first = cecbs.batch(scenes(data), seeds=[1], configs=CONFIGS, output=out, time_limit=10, quiet=True)
    assert (first.run, first.skipped) == (4, 0)
    _, before = read_csv(out / "results.csv")
    again = cecbs.batch(scenes(data), seeds=[1, 2], configs=CONFIGS, output=out, time_limit=10, quiet=True)
    assert (again.total, again.skipped, again.run) == (8, 4, 4)
    header, rows = read_csv(out / "results.csv")
    assert rows[:4] == before and len(rows) == 8
    # The summary, computed here from the CSV.
    col = {name: k for k, name in enumerate(header)}
    for s in again.summaries:
        mine = [r for r in rows if r[col["config"]] == s.config]
        runtimes = [float(r[col["runtime_s"]]) for r in mine]
        ratios = [float(r[col["ratio"]]) for r in mine if r[col["status"]] == "solved"]
        assert s.runs == len(mine) == 4
        assert s.solved == sum(r[col["status"]] == "solved" for r in mine)
        assert s.median_runtime_s == pytest.approx(statistics.median(runtimes), abs=0)
        assert s.max_runtime_s == max(runtimes)
        assert s.median_ratio == pytest.approx(statistics.median(ratios), abs=0)
        assert s.failures == {}
    assert [s.config for s in again.summaries] == ["pp", "cbs"]
    assert again.table() == cecbs.summary_table(cecbs.summarize_csv(str(out / "results.csv")))
    # A third time: nothing left to run, the same summary.
    third = cecbs.batch(scenes(data), seeds=[1, 2], configs=CONFIGS, output=out, time_limit=10, quiet=True)
    assert (third.skipped, third.run) == (8, 0) and third.table() == again.table()
    # Other settings will not resume into the CSV, as with the CLI.
    with pytest.raises(ValueError, match=r"configuration cbs made with the settings 'time_limit=10 eta_max=3000'; this batch runs with 'time_limit=10'"):
        cecbs.batch(scenes(data), seeds=[1], configs={"cbs": {"algorithm": "cecbs"}}, output=out,
                    time_limit=10, quiet=True)


def test_a_process_pool_and_a_thread_pool_give_the_serial_rows(data, tmp_path):
    serial = cecbs.batch(scenes(data), seeds=[3], output=tmp_path / "serial", time_limit=10, algorithm="pp",
                         quiet=True)
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        cecbs.batch(scenes(data), seeds=[3], output=tmp_path / "threads", executor=pool, time_limit=10,
                    algorithm="pp", quiet=True)
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        cecbs.batch(scenes(data), seeds=[3], output=tmp_path / "processes", executor=pool, time_limit=10,
                    algorithm="pp", quiet=True)
    assert serial.run == 2
    for name in ("threads", "processes"):
        assert stable(tmp_path / name / "results.csv") == stable(tmp_path / "serial" / "results.csv")


def test_a_dask_cluster_of_two_worker_processes_gives_the_cli_rows(data, cli, tmp_path):
    distributed = pytest.importorskip("distributed")
    seeds = ["--seeds", "1..3"]
    subprocess.run([cli, "batch", *scenes(data), *seeds, "-q", "-o", str(tmp_path / "cli"), "--time-limit", "10",
                    "--algorithm", "pp"], check=True)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=50) as cluster, distributed.Client(cluster) as client:
        result = cecbs.batch(scenes(data), seeds=[1, 2, 3], output=tmp_path / "dask",
                             executor=client.get_executor(), time_limit=10, algorithm="pp", quiet=True)
        assert len(client.scheduler_info()["workers"]) == 2
    assert (result.run, result.solved) == (6, 6)
    assert stable(tmp_path / "dask" / "results.csv") == stable(tmp_path / "cli" / "results.csv")
    assert sorted(p.name for p in (tmp_path / "dask").iterdir()) == sorted(p.name for p in (tmp_path / "cli").iterdir())


def test_bad_input_raises_naming_it(data, tmp_path):
    scene = scenes(data)[:1]
    with pytest.raises(FileNotFoundError, match=r"no_such\.yaml"):
        cecbs.batch([str(data / "no_such.yaml")], output=tmp_path)
    with pytest.raises(ValueError, match=r"batch: unknown planner setting 'eta_mx' \(did you mean 'eta_max'\?\)"):
        cecbs.batch(scene, output=tmp_path, eta_mx=100)
    with pytest.raises(ValueError, match=r"configuration 'pp': unknown planner setting 'algoritm'"):
        cecbs.batch(scene, output=tmp_path, configs={"pp": {"algoritm": "pp"}})
    with pytest.raises(ValueError, match=r"configuration name 'p p' may hold only letters, digits, '_' and '-'"):
        cecbs.batch(scene, output=tmp_path, configs={"p p": None})
    with pytest.raises(ValueError, match=r"'seed' is chosen per run by the batch"):
        cecbs.batch(scene, output=tmp_path, seed=3)
    with pytest.raises(ValueError, match=r"planner.eta_max: expected a non-negative integer, got the string"):
        cecbs.batch(scene, output=tmp_path, eta_max="3000")
    with pytest.raises(ValueError, match=r"bad seed -1"):
        cecbs.batch(scene, output=tmp_path, seeds=[-1])
    with pytest.raises(TypeError, match=r"configs must be a dict"):
        cecbs.batch(scene, output=tmp_path, configs=["pp"])
    assert list(tmp_path.iterdir()) == []  # refused before anything was written


def test_merged_shards_are_the_whole_batch(data, cli, tmp_path):
    for k in (1, 2):
        cecbs.batch(scenes(data), seeds=[1, 2], configs=CONFIGS, output=tmp_path / "out",
                    csv=tmp_path / f"shard{k}.csv", shard=f"{k}/2", time_limit=10, quiet=True)
    whole = cecbs.batch(scenes(data), seeds=[1, 2], configs=CONFIGS, output=tmp_path / "whole", time_limit=10,
                        quiet=True)
    merged = tmp_path / "merged.csv"
    r = subprocess.run([cli, "batch", "--merge", str(merged), str(tmp_path / "shard2.csv"),
                        str(tmp_path / "shard1.csv")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert stable(merged) == stable(tmp_path / "whole" / "results.csv")
    header, rows = read_csv(merged)
    keys = [(row[0], row[header.index("config")], int(row[1])) for row in rows]
    assert keys == sorted(keys)  # the batch's order, configurations by name
    # The whole batch's figures but the timings, the configurations in the merged rows' order.
    def figures(summaries):
        return [(s.config, s.runs, s.solved, s.median_ratio, s.failures) for s in summaries]
    assert figures(cecbs.summarize_csv(str(merged))) == sorted(figures(whole.summaries))
    assert cecbs.merge_csvs([str(tmp_path / "shard1.csv"), str(tmp_path / "shard2.csv")],
                            str(tmp_path / "again.csv")) == 8
    assert (tmp_path / "again.csv").read_text() == merged.read_text()
