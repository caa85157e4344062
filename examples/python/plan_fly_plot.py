"""Plans the built-in open field, flies the plan and plots the run: plan_fly_plot.py [figure.png]."""

import sys

import matplotlib.pyplot as plt
import numpy as np

import marsupial

figure_path = sys.argv[1] if len(sys.argv) > 1 else "open_field.png"

# Plan: a short deterministic search on the built-in world, then fly it on the exact tether.
scenario = marsupial.Scenario.builtin("open_field").replace(
    {"planner": {"stop_rule": "iterations", "iterations": 700}, "seed": 1}
)
plan = marsupial.plan(scenario)
print(f"plan: {plan.status}, {len(plan.times)} waypoints, {plan.times[-1]:.1f} s")
run = marsupial.simulate(plan)
run.save(figure_path.rsplit(".", 1)[0] + "_run")  # the run folder beside the figure
metrics = marsupial.evaluate(run)
tether_m = metrics["min_dist"]["tether"]["value"]
print(f"run: {run.status}, validated {metrics['validation']['validated']}, "
      f"tether clearance {tether_m:.2f} m, folder {run.dir}")

uav, ugv, tether = run.uav, run.ugv, run.tether
fig, (top, side) = plt.subplots(1, 2, figsize=(12, 5))

# Top view: planned and flown paths, and the tether every few seconds.
top.plot(plan.ugv[:, 0], plan.ugv[:, 1], "o--", color="tab:brown", ms=3, label="UGV plan")
top.plot(ugv["p"][:, 0], ugv["p"][:, 1], color="tab:brown", label="UGV flown")
top.plot(plan.uav[:, 0], plan.uav[:, 1], "o--", color="tab:blue", ms=3, label="UAV plan")
top.plot(uav["p"][:, 0], uav["p"][:, 1], color="tab:blue", label="UAV flown")
for frame in range(0, len(tether["t"]), 50):
    joints = tether["joints"][frame]
    hanging = joints[~np.isnan(joints[:, 0])]
    top.plot(hanging[:, 0], hanging[:, 1], color="0.6", lw=0.8)
top.set(xlabel="x [m]", ylabel="y [m]", title="open_field, top view", aspect="equal")
top.legend(loc="best", fontsize=8)

# Over time: UAV height and the tether's tension at the UAV, flown against planned.
side.plot(uav["t"], uav["p"][:, 2], color="tab:blue", label="UAV height [m]")
side.plot(ugv["t"], ugv["tension_uav"], color="tab:red", label="tension at the UAV [N]")
side.plot(plan.times, plan.tension_uav, "x", color="tab:red", label="planned tension [N]")
side.set(xlabel="time [s]", title="height and tension")
side.legend(loc="best", fontsize=8)

fig.tight_layout()
fig.savefig(figure_path, dpi=100)
print(f"figure: {figure_path}")
