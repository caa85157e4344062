# The theatre of the real experiments (teatro.bt) with the reference planner's start, goal and
# workspace from the evaluation data checked out beside this repository (../shared/data).
map:
  path: ../../../shared/data/maps/teatro.bt
workspace:
  file: ../../../shared/data/scenarios/teatro_wall_workspace.yaml
start:
  file: ../../../shared/data/scenarios/teatro_wall_starts.yaml
  key: test_1
goal:
  file: ../../../shared/data/scenarios/teatro_wall_goals.yaml
  key: teatro_wall_pos_final_1
  tolerance: 0.2
seed: 1
# The wall stands about as high as the outlet: at the default tracking tolerances few tether
# lengths clear it over the whole tolerance ball, and a robust search of 30 s finds a path for
# some seeds only (seed 0 in 26 s, this seed 1 none; docs/planner.md, "Robust lengths measured").
# This example plans nominal lengths, so that it is solved in seconds.
planner:
  robust_lengths: false
