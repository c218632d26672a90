"""Scenarios, files, the validator, the bound, the generator and plot from Python."""

import io
import math
import subprocess

import matplotlib.pyplot as plt
import numpy as np

import pytest

import cecbs


def disk(start, goal, **more):
    return {"start": start, "goal": goal, "radius": 2, **more}


def test_load_scenario_reads_the_bundled_scenes(data):
    scenario = cecbs.load_scenario(str(data / "boxes_crossing.yaml"))
    assert len(scenario) == 3 and scenario.bounds == ((0, 0), (200, 200))
    assert len(scenario.obstacles) == 2 and scenario.obstacle_boxes.shape == (2, 4)
    assert scenario.obstacles[0]["type"] == "box"
    b2 = scenario.agents[2]
    assert b2["shape"]["type"] == "polygon" and b2["shape"]["vertices"].shape == (4, 2)
    assert b2["heading"] == "tangent"
    assert scenario.source == str(data / "boxes_crossing.yaml")


def test_bad_input_raises_value_error_with_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("map: {dimensions: [10, 10]}\nagents:\n  - {name: a, start: [1, 1], goal: [5, 5], raduis: 1}\n")
    with pytest.raises(ValueError, match=r"bad.yaml:3:\d+: agents\[0\].raduis: unknown key 'raduis' \(did you mean 'radius'\?\)"):
        cecbs.load_scenario(str(bad))
    with pytest.raises(ValueError, match=r"^agents\[0\].raduis: unknown key 'raduis' \(did you mean 'radius'\?\)$"):
        cecbs.Scenario(width=10, height=10, agents=[{"start": (1, 1), "goal": (5, 5), "raduis": 1}])
    with pytest.raises(ValueError, match=r"agents\[0\].radius: .*radius"):
        cecbs.Scenario(width=10, height=10, agents=[disk((1, 1), (5, 5), radius=-1)])
    with pytest.raises(ValueError, match=r"agents\[0\].start"):
        cecbs.Scenario(width=10, height=10, agents=[disk((1, 1, 1), (5, 5))])
    with pytest.raises(ValueError, match=r"check_scenario: .*agents\[1\].start"):
        cecbs.Scenario(width=10, height=10, agents=[disk((3, 3), (7, 7)), disk((4, 3), (3, 7))])
    with pytest.raises(ValueError, match=r"vertices: .*clockwise"):
        cecbs.Scenario(width=10, height=10,
                       agents=[{"start": (5, 5), "goal": (6, 6),
                                "shape": {"type": "polygon", "vertices": [[-1, -1], [-1, 1], [1, 0]]}}])
    with pytest.raises(ValueError, match=r"a disk has no heading"):
        cecbs.Scenario(width=10, height=10, agents=[disk((3, 3), (7, 7), heading="fixed")])


def test_a_missing_file_raises_file_not_found_error(tmp_path):
    missing = tmp_path / "no_such.yaml"
    for read in (cecbs.load_scenario, cecbs.read_solution):
        with pytest.raises(FileNotFoundError) as raised:
            read(str(missing))
        assert raised.value.filename == str(missing)
    # A file that is there but unreadable as one is still a ValueError with the reader's words.
    with pytest.raises(ValueError, match=r"it is a directory"):
        cecbs.load_scenario(str(tmp_path))


def test_plot_draws_without_a_display(data):
    scenario = cecbs.load_scenario(str(data / "boxes_crossing.yaml"))
    fig, ax = plt.subplots()
    cecbs.plot(ax, scenario)  # no plan: the bodies at their starts
    assert len(ax.patches) == 1 + 2 + 3  # bounds, obstacles, bodies
    solution = cecbs.solve(scenario, seed=1, time_limit=60)
    assert solution.status == "solved"
    fig, ax = plt.subplots()
    cecbs.plot(ax, scenario, solution, t=solution.makespan / 2)
    assert len(ax.lines) == 3 * 3  # per agent: path, start, goal
    x, y, theta = solution.pose_at("b0", solution.makespan / 2)
    body = ax.patches[-3].get_xy()
    assert np.allclose(body[:-1], scenario.outline(0, x, y, theta))
    png = io.BytesIO()
    fig.savefig(png, format="png")
    assert png.getvalue()[:8] == b"\x89PNG\r\n\x1a\n"
    plt.close("all")


def test_solutions_round_trip_and_never_replace_the_scenario(data, tmp_path):
    scenario = cecbs.load_scenario(str(data / "star3.yaml"))
    solution = cecbs.solve(scenario, seed=2)
    path = tmp_path / "plan.yaml"
    cecbs.write_solution(str(path), scenario, solution)
    back = cecbs.read_solution(str(path))
    assert back.status == "solved" and back.sum_of_costs == solution.sum_of_costs
    for name in solution.agents:
        assert np.array_equal(back.paths[name], solution.paths[name])
    assert cecbs.validate(scenario, back).valid
    with pytest.raises(ValueError, match="the scenario"):
        cecbs.write_solution(scenario.source, scenario, solution)


def test_validate_reports_violations(tmp_path):
    scenario = cecbs.Scenario(width=20, height=20, agents=[disk((2, 10), (18, 10)), disk((18, 10), (2, 10))])
    head_on = tmp_path / "head_on.yaml"
    head_on.write_text(
        "status: solved\nstatistics: {sum_of_costs: 32, makespan: 16}\nschedule:\n"
        "  a0: [{x: 2, y: 10, t: 0}, {x: 18, y: 10, t: 16}]\n"
        "  a1: [{x: 18, y: 10, t: 0}, {x: 2, y: 10, t: 16}]\n")
    report = cecbs.validate(scenario, cecbs.read_solution(str(head_on)))
    assert not report and report.summary.startswith("invalid")
    overlap = [v for v in report.violations if v.kind == "agent_overlap"]
    assert overlap and {overlap[0].agent, overlap[0].other} == {"a0", "a1"}
    assert 0 < overlap[0].t < 16
    assert overlap[0].position is not None
    # A violation of the whole plan (here: a0 has no schedule, a2 is nobody) has no time or place.
    partial = tmp_path / "partial.yaml"
    partial.write_text("status: solved\nschedule:\n  a1: [{x: 18, y: 10, t: 0}, {x: 2, y: 10, t: 16}]\n"
                       "  a2: [{x: 5, y: 5, t: 0}]\n")
    report = cecbs.validate(scenario, cecbs.read_solution(str(partial)))
    placeless = [v for v in report.violations if v.kind in ("missing_agent", "unknown_agent")]
    assert {v.kind for v in placeless} == {"missing_agent", "unknown_agent"}
    assert all(v.t is None and v.position is None for v in placeless)
    timeout = tmp_path / "timeout.yaml"
    timeout.write_text("status: timeout\n")
    report = cecbs.validate(scenario, cecbs.read_solution(str(timeout)))
    assert report.summary == "invalid: status 'timeout' is not a solved plan (nothing to check)"


def test_bound_and_generate_match_the_cli(data, cli):
    scene = str(data / "star3.yaml")
    by_cli = subprocess.run([cli, "bound", scene, "--yaml"], check=True, capture_output=True, text=True).stdout
    bound = cecbs.bound(cecbs.load_scenario(scene))
    assert f"lower_bound: {bound['lower_bound']!r}" in by_cli
    assert f"sum_of_lengths: {bound['sum_of_lengths']!r}" in by_cli
    assert bound["all_reachable"] and [a["name"] for a in bound["agents"]] == ["a0", "a1", "a2"]
    # Waits allowed: the bound on the sum of arrival times; without waits, on the sum of lengths.
    assert bound["objective"] == "flowtime" and bound["lower_bound"] == bound["flowtime"]
    slow = cecbs.Scenario([{"start": (10, 10), "goal": (50, 10), "radius": 2, "speed": 0.5}], width=60, height=20)
    assert cecbs.bound(slow)["lower_bound"] == pytest.approx(80) and cecbs.bound(slow)["sum_of_lengths"] == 40
    never = cecbs.Scenario([{"start": (10, 10), "goal": (50, 10), "radius": 2, "speed": 0.5}], width=60,
                           height=20, planner={"waiting": "never"})
    assert cecbs.bound(never)["objective"] == "sum_of_lengths" and cecbs.bound(never)["lower_bound"] == 40
    assert cecbs.bound(never)["agents"][0]["arrival_time"] == pytest.approx(80)

    args = ["--seed", "7", "--size", "300", "200", "--obstacles", "6", "--obstacle-size", "10", "40",
            "--agents", "4", "--radius-range", "2", "5", "--speed", "1.5"]
    text = subprocess.run([cli, "generate", *args, "-o", "-"], check=True, capture_output=True, text=True).stdout
    generated = cecbs.generate(seed=7, size=(300, 200), obstacles=6, obstacle_size=(10, 40), agents=4,
                               radius_range=(2, 5), speed=1.5)
    assert text.split("\n", 1)[1] == generated.to_yaml()  # after the comment line
    with pytest.raises(ValueError, match=r"generate: obstacles must be in \[0, 1000000\]"):
        cecbs.generate(obstacles=1000001)
    # No obstacle size asked for: the default sides fit a small map, and the real problem is named.
    with pytest.raises(RuntimeError, match=r"no start and goal found in 1000 attempts") as refused:
        cecbs.generate(size=(20, 20), agents=50, radius=3)
    assert "obstacle_max" not in str(refused.value)
    small = cecbs.generate(size=(30, 25), obstacles=2, agents=1, radius=1)
    assert all(x1 - x0 <= 25 and y1 - y0 <= 25 for x0, y0, x1, y1 in small.obstacle_boxes)


def test_obstacles_of_every_shape_from_dicts_and_rows(tmp_path):
    obstacles = [
        [10, 10, 20, 30],
        {"min": [60, 60], "max": [61, 70]},
        {"type": "circle", "center": [50, 50], "radius": 8},
        {"type": "polygon", "vertices": [[70, 10], [90, 10], [80, 30]]},
    ]
    scenario = cecbs.Scenario(width=100, height=100, obstacles=obstacles,
                              agents=[disk((5, 5), (95, 95))])
    kinds = [o["type"] for o in scenario.obstacles]
    assert kinds == ["box", "box", "circle", "polygon"]
    assert scenario.obstacles[2]["center"] == (50, 50) and scenario.obstacles[2]["radius"] == 8
    assert scenario.obstacles[3]["vertices"].shape == (3, 2)
    assert scenario.obstacle_boxes[2].tolist() == [42, 42, 58, 58]
    path = tmp_path / "shapes.yaml"
    path.write_text(scenario.to_yaml())
    back = cecbs.load_scenario(str(path))
    assert back.to_yaml() == scenario.to_yaml()
    fig, ax = plt.subplots()
    cecbs.plot(ax, back)
    assert len(ax.patches) == 1 + 4 + 1  # bounds, obstacles, body
    with pytest.raises(ValueError, match=r"map.obstacles\[0\].vertices: Obstacle::polygon: vertices are in "
                                         r"clockwise order"):
        cecbs.Scenario(width=10, height=10, agents=[disk((5, 5), (6, 6))],
                       obstacles=[{"type": "polygon", "vertices": [[0, 0], [0, 1], [1, 0]]}])
    with pytest.raises(ValueError, match=r"map.obstacles\[0\]: Obstacle::circle: radius must be finite and > 0"):
        cecbs.Scenario(width=10, height=10, agents=[disk((5, 5), (6, 6))],
                       obstacles=[{"type": "circle", "center": [1, 1], "radius": 0}])
    with pytest.raises(ValueError, match=r"map.obstacles\[0\].centre: unknown key"):
        cecbs.Scenario(width=10, height=10, agents=[disk((5, 5), (6, 6))],
                       obstacles=[{"type": "circle", "centre": [1, 1], "radius": 1}])


def test_generate_draws_obstacles_of_the_shape_asked_for():
    for shape in ("box", "circle", "polygon"):
        scenario = cecbs.generate(seed=2, size=(200, 200), obstacles=6, agents=2, obstacle_shape=shape)
        assert {o["type"] for o in scenario.obstacles} == {shape}
    mixed = cecbs.generate(seed=2, size=(300, 300), obstacles=30, agents=2, obstacle_shape="mixed")
    assert {o["type"] for o in mixed.obstacles} == {"box", "circle", "polygon"}
    with pytest.raises(ValueError, match=r"generate: obstacle_shape: unknown key 'ellipse'"):
        cecbs.generate(obstacle_shape="ellipse")


def test_car_agents_round_trip_and_are_planned():
    car = {"name": "c0", "start": (10, 10, 90), "goal": (40, 40), "radius": 1, "speed": 1,
           "kinematics": {"type": "car", "turning_radius": 3, "reverse": True}}
    scenario = cecbs.Scenario(width=50, height=50, agents=[car])
    back = scenario.agents[0]
    assert back["start"] == pytest.approx((10, 10, 90))
    assert back["goal"] == pytest.approx((40, 40))
    assert back["kinematics"] == {"type": "car", "turning_radius": 3, "reverse": True}
    again = cecbs.Scenario(width=50, height=50, agents=[back])
    assert again.agents[0] == back
    with pytest.raises(ValueError, match=r"a car starts at a heading"):
        cecbs.Scenario(width=50, height=50, agents=[dict(car, start=(10, 10))])
    with pytest.raises(ValueError, match=r"agents\[0\].kinematics.reverse: expected True or False"):
        cecbs.Scenario(width=50, height=50, agents=[dict(car, kinematics={"type": "car", "turning_radius": 3,
                                                                          "reverse": "yes"})])
    solution = cecbs.solve(scenario, seed=1, time_limit=60)
    assert solution.status == "solved", solution.message
    assert cecbs.validate(scenario, solution).valid
    xyt = solution.paths["c0"]
    assert xyt.shape[1] == 4 and tuple(xyt[-1, :2]) == pytest.approx((40, 40))
    assert xyt[0, 3] == pytest.approx(math.radians(90))
    pieces = solution.pieces["c0"]
    assert len(pieces) == xyt.shape[0] - 1
    assert all(abs(k) <= 1 / 3 * (1 + 1e-9) and gear in ("forward", "reverse", "stop") for k, gear in pieces)
    with pytest.raises(ValueError, match=r"algorithm 'grid-cbs' does not plan cars; use cecbs, pp or auto"):
        cecbs.solve(scenario, algorithm="grid-cbs")
