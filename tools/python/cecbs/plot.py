"""cecbs.plot: a scenario, and a plan for it, on a matplotlib Axes."""

import math

# matplotlib is imported inside plot(), so that `import cecbs` works without it.


def _pose(scenario_agent, solution, t):
    """(x, y, theta) of an agent: on its plan at time t, else at its start."""
    name = scenario_agent["name"]
    if solution is not None and t is not None and name in solution.agents:
        return solution.pose_at(name, t)
    x, y = scenario_agent["start"]
    if scenario_agent.get("heading") == "fixed":
        return x, y, math.radians(scenario_agent["theta"])
    if solution is not None and name in solution.agents:
        return solution.pose_at(name, 0.0)
    gx, gy = scenario_agent["goal"]
    return x, y, math.atan2(gy - y, gx - x)  # a tangent heading looks towards its goal


def plot(ax, scenario, solution=None, t=None, *, colors=None, show_paths=True):
    """Draws the bounds, the obstacles, each agent's start (circle) and goal
    (cross) markers, its path when `solution` holds a plan, and its body: at
    time `t` on the plan when both are given, else at its start (polygon bodies
    turned to their heading). Agents keep one colour each (matplotlib's tab20
    colours, the ten dark ones first, unless `colors` is given). Returns `ax`."""
    import matplotlib.patches as patches
    import matplotlib.pyplot as plt

    (x0, y0), (x1, y1) = scenario.bounds
    ax.add_patch(patches.Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="black", lw=1.0))
    for obstacle in scenario.obstacles:
        style = dict(facecolor="0.55", edgecolor="0.3")
        if obstacle["type"] == "circle":
            ax.add_patch(patches.Circle(obstacle["center"], obstacle["radius"], **style))
        elif obstacle["type"] == "polygon":
            ax.add_patch(patches.Polygon(obstacle["vertices"], closed=True, **style))
        else:
            (ox0, oy0), (ox1, oy1) = obstacle["min"], obstacle["max"]
            ax.add_patch(patches.Rectangle((ox0, oy0), ox1 - ox0, oy1 - oy0, **style))
    # tab20's dark shades first (ten distinct hues), then its light ones.
    palette = colors or [plt.cm.tab20((2 * k) % 20 + (k // 10) % 2) for k in range(len(scenario))]
    has_plan = solution is not None and solution.status in ("solved", "solved_on_grid")
    for i, agent in enumerate(scenario.agents):
        color = palette[i % len(palette)]
        name = agent["name"]
        if has_plan and show_paths and name in solution.agents:
            xyt = solution.paths[name]
            ax.plot(xyt[:, 0], xyt[:, 1], color=color, lw=1.2, label=name)
        ax.plot(*agent["start"], marker="o", color=color, ms=4, ls="none")
        ax.plot(*agent["goal"], marker="x", color=color, ms=6, ls="none")
        x, y, theta = _pose(agent, solution if has_plan else None, t)
        if "radius" in agent:
            ax.add_patch(patches.Circle((x, y), agent["radius"], facecolor=color, alpha=0.6, edgecolor=color))
        else:
            outline = scenario.outline(i, x, y, theta)
            ax.add_patch(patches.Polygon(outline, closed=True, facecolor=color, alpha=0.6, edgecolor=color))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    if t is not None:
        ax.set_title(f"t = {t:g}")
    return ax
