# Dribbling A/B through the slalom (issue 10 item 4, issue 11 arms with a behaviour): every arm
# dribbles the ball from 0.3 m ahead of each start to the goal with a different planner for the
# robot and for the ball's line of travel; 3 starts x 20 seeds, the same seeds for every arm.
#   build/turf experiment scenarios/ab_dribble.yaml --out out/ab_dribble
# episodes.csv counts the robot's contacts and the ball's post contacts apart
# (ball_post_contacts), as the SPL 2021 obstacle challenge did.
name: ab_dribble
description: "Dribbling the ball through the slalom: the remedied field, RRTConnect and BIT* as the dribbler's planner"
scenarios: [slalom_dribble.yaml]
starts: [center, left, right]
seeds: "1-20"
arms:
  - name: dribble_navfn
    planner: potential_field_navfn
    behaviour: dribble
  - name: dribble_rrtconnect
    planner: ompl_rrtconnect
    behaviour: dribble
  - name: dribble_bitstar
    planner: ompl_bitstar
    behaviour: dribble
