# The issue 11 speed benchmark: a 300-episode slalom A/B (2 arms x 3 starts x 50 seeds, cameras
# on, the kinematic tier). The figure is the wall time of
#   build/turf experiment scenarios/ab_speed.yaml --out out/ab_speed_j1 --jobs 1
#   build/turf experiment scenarios/ab_speed.yaml --out out/ab_speed_j2 --jobs 2
# (docs/experiments.md, "Speed"); both write the same reproducible columns of episodes.csv.
name: ab_speed
description: "The remedied field against BIT* on the slalom: the speed benchmark of issue 11"
scenarios: [slalom.yaml]
starts: [center, left, right]
seeds: "1-50"
arms:
  - name: pf_navfn
    planner: potential_field_navfn
  - name: bitstar
    planner: ompl_bitstar
