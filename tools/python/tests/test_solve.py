"""cecbs.solve from Python: the CLI's checked solve path, the same plans as the CLI."""

import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import cecbs


def test_bundled_scene_solves_and_validates(data):
    scenario = cecbs.load_scenario(str(data / "star3.yaml"))
    solution = cecbs.solve(scenario, seed=1, time_limit=60)
    assert solution.status == "solved"
    report = cecbs.validate(scenario, solution)
    assert report and report.valid and report.violations == []
    assert solution.agents == ["a0", "a1", "a2"]
    for name, xyt in solution.paths.items():
        assert xyt.shape[1] == 3 and xyt.shape[0] >= 2
        assert xyt[0, 2] == 0.0 and np.all(np.diff(xyt[:, 2]) >= 0)
    stats = solution.statistics
    assert stats["sum_of_costs"] == solution.sum_of_costs > 0
    assert stats["makespan"] == solution.makespan == max(p[-1, 2] for p in solution.paths.values())
    assert stats["seed"] == 1 and stats["high_level_expanded"] >= 1
    spline = solution.splines["a0"]
    assert len(spline["knots"]) == len(spline["control_points"]) + spline["degree"] + 1
    assert spline["control_points"].shape[1] == 2


def sections(yaml_text):
    """The solution file without its statistics (run times differ between runs)."""
    head, rest = yaml_text.split("statistics:", 1)
    return head + rest[rest.index("\nsettings:"):]


def test_arrays_match_the_cli_for_the_same_seed(data, cli, tmp_path):
    scene = str(data / "star3.yaml")
    out = tmp_path / "cli.yaml"
    subprocess.run([cli, "solve", scene, "-o", str(out), "--seed", "3", "--quiet"], check=True)
    by_cli = cecbs.read_solution(str(out))
    scenario = cecbs.load_scenario(scene)
    mine = cecbs.solve(scenario, seed=3)
    assert mine.status == by_cli.status == "solved"
    assert mine.sum_of_costs == by_cli.sum_of_costs
    for name in by_cli.agents:
        assert np.array_equal(mine.paths[name], by_cli.paths[name])
        assert np.array_equal(mine.splines[name]["control_points"], by_cli.splines[name]["control_points"])
    # write_solution writes the file the CLI writes, byte for byte outside the timings.
    written = tmp_path / "py.yaml"
    cecbs.write_solution(str(written), scenario, mine)
    assert sections(written.read_text()) == sections(out.read_text())


def test_a_typo_in_a_planner_setting_raises():
    scenario = cecbs.Scenario(width=100, height=100, agents=[{"start": (10, 10), "goal": (90, 90), "radius": 2}])
    with pytest.raises(ValueError, match=r"unknown planner setting 'eta_mx' \(did you mean 'eta_max'\?\)"):
        cecbs.solve(scenario, eta_mx=100)
    with pytest.raises(ValueError, match=r"planner.waiting"):
        cecbs.solve(scenario, waiting="sometimes")
    with pytest.raises(ValueError, match=r"--suboptimality applies only to --algorithm auto and cecbs"):
        cecbs.solve(scenario, algorithm="pp", suboptimality=2)
    with pytest.raises(ValueError, match=r"--conflict-avoidance applies only to --algorithm auto and cecbs"):
        cecbs.solve(scenario, algorithm="pp", conflict_avoidance=0)
    with pytest.raises(ValueError, match=r"'conflict_avoidance' must not exceed suboptimality - 1"):
        cecbs.solve(scenario, suboptimality=1.5, conflict_avoidance=0.6)
    with pytest.raises(ValueError, match=r"--cell applies only to --algorithm grid-cbs"):
        cecbs.solve(scenario, cell=2)
    with pytest.raises(ValueError, match=r"planner.algorithm: expected auto or cecbs or pp or grid-cbs, got 'ccbs'"):
        cecbs.solve(scenario, algorithm="ccbs")
    # A string is a string, as a quoted number in a file: a number setting refuses it.
    with pytest.raises(ValueError, match=r"planner.eta_max: expected a non-negative integer, got the string \"3000\""):
        cecbs.solve(scenario, eta_max="3000")
    with pytest.raises(ValueError, match=r"--time-limit 0: high-level setting 'time_limit' must be > 0"):
        cecbs.solve(scenario, time_limit=0)


def test_settings_are_the_planner_settings():
    scenario = cecbs.Scenario(width=100, height=100, agents=[{"start": (10, 10), "goal": (90, 90), "radius": 2}])
    solution = cecbs.solve(scenario, seed=5, waiting="never", eta_max=800, min_angle=60.0, keep_tree=False)
    assert solution.status == "solved"
    # The values in force, typed: numbers as numbers, booleans as booleans.
    assert solution.settings["waiting"] == "never"
    assert solution.settings["eta_max"] == 800 and isinstance(solution.settings["eta_max"], int)
    assert solution.settings["min_angle"] == 60.0 and isinstance(solution.settings["min_angle"], float)
    assert solution.settings["seed"] == 5
    assert solution.settings["polish"] is True  # auto: on for CE-CBS
    assert solution.settings["keep_tree"] is False
    assert solution.settings["step"] == "auto"
    assert solution.settings["s_schedule"] == "auto"
    assert solution.settings["lns_neighbourhood"] == 1  # 8, capped at one less than the agents
    # The default, auto, records the settings of the stage that planned: CE-CBS, with a quarter of 60 s.
    assert solution.settings["algorithm"] == "auto" and solution.settings["solved_by"] == "cecbs"
    assert solution.settings["time_limit"] == 15.0 and isinstance(solution.settings["time_limit"], float)
    plain = cecbs.solve(scenario, seed=5, polish=False, s_schedule=[4, 0.5])
    assert plain.settings["polish"] is False and "polish_replans" not in plain.statistics
    assert plain.settings["s_schedule"] == [4, 0.5]
    assert cecbs.solve(scenario, algorithm="pp").status == "solved"
    grid = cecbs.solve(scenario, algorithm="grid-cbs", cell=2.0, inflate=True)
    assert grid.status == "solved"
    assert (grid.settings["algorithm"], grid.settings["cell"], grid.settings["inflate"]) == ("grid-cbs", 2, True)


def test_a_scene_built_from_numpy_arrays_solves():
    obstacles = np.array([[40.0, 0.0, 60.0, 45.0], [40.0, 55.0, 60.0, 100.0]])
    agents = [
        {"name": "left", "start": np.array([10.0, 50.0]), "goal": (90, 50), "radius": 3, "speed": 2},
        {"name": "right", "start": (90, 40), "goal": (10, 40), "radius": 3},
    ]
    scenario = cecbs.Scenario(width=100, height=100, obstacles=obstacles, agents=agents)
    assert np.array_equal(scenario.obstacle_boxes, obstacles)
    solution = cecbs.solve(scenario, seed=1, time_limit=60)
    assert solution.status == "solved"
    assert cecbs.validate(scenario, solution).valid
    assert solution.paths["left"][-1, :2].tolist() == [90, 50]


def test_a_polygon_body_carries_its_heading():
    scenario = cecbs.Scenario(
        bounds=((0, 0), (100, 60)),
        agents=[
            {"start": (15, 30), "goal": (85, 30), "shape": {"type": "box", "size": (8, 4)}},
            {"start": (50, 10), "goal": (50, 50), "heading": "fixed", "theta": 90,
             "shape": {"type": "polygon", "vertices": [[-3, -2], [4, 0], [-3, 2]]}},
        ],
    )
    solution = cecbs.solve(scenario, seed=1, time_limit=60)
    assert solution.status == "solved", solution.message
    assert cecbs.validate(scenario, solution).valid
    for xyt in solution.paths.values():
        assert xyt.shape[1] == 4
    assert np.allclose(solution.paths["a1"][:, 3], np.pi / 2)
    assert np.isclose(solution.pose_at("a1", 1e9)[2], np.pi / 2)


def test_ctrl_c_stops_the_search():
    # 40 agents among 20 rectangles: CE-CBS does not solve it within a minute.
    scenario = cecbs.generate(seed=1, obstacles=20, agents=40)
    # The timer thread runs only because solve releases the GIL.
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    # A process started in the background (a test runner's child, say) may have SIGINT ignored.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            cecbs.solve(scenario, seed=1, time_limit=120)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    assert time.monotonic() - start < 20
