# Dribbling through the paper's slalom (issue 10): the same 10 posts, goal and starts as
# slalom.yaml, with the ball 0.3 m ahead of each start. The robot must bring the ball to the
# goal point: `reached` when the ball rests within 0.3 m of (3, 0). Ball-post contacts are
# counted apart from the robot's own contacts (result.json, episodes.csv), as the SPL 2021
# obstacle challenge penalised them differently; a robot-post contact ends the episode.
#   build/turf run scenarios/slalom_dribble.yaml --start center --planner potential_field_navfn --out out/dribble
name: slalom_dribble
description: "Dribble the ball through the seed paper's slalom: ball 0.3 m ahead of each start, goal (3, 0)"
fidelity: kinematic
behaviour: dribble
goal: [3.0, 0.0]
default_start: center
starts:
  center: {at: [0.0, 0.0], heading_deg: 0, ball: [0.3, 0.0]}
  left: {at: [0.0, 0.8], heading_deg: 0, ball: [0.3, 0.8]}
  right: {at: [0.0, -0.8], heading_deg: 0, ball: [0.3, -0.8]}
field:
  centre: [1.5, 0.0]
  soccer_goals: true
post_defaults: {radius_m: 0.10, height_m: 0.90, rgb: [25, 25, 30]}
posts:
  - {at: [0.8, -1.2]}
  - {at: [0.8, -0.4]}
  - {at: [0.8, 0.4]}
  - {at: [0.8, 1.2]}
  - {at: [1.6, -0.8]}
  - {at: [1.6, 0.0]}
  - {at: [1.6, 0.8]}
  - {at: [2.4, -0.8]}
  - {at: [2.4, 0.0]}
  - {at: [2.4, 0.8]}
goalpost_defaults: {radius_m: 0.05, height_m: 0.90, rgb: [60, 200, 90]}
goalposts:
  - {at: [3.5, -0.75]}
  - {at: [3.5, 0.75]}
ball: {at: [0.3, 0.0]}
episode:
  duration_s: 150
  ball_goal_tolerance_m: 0.3
  stop_on_collision: true
  stuck: {enabled: true, progress_m: 0.1, window_s: 20.0}
agent:
  planner: potential_field_navfn
  yaw_source: imu
  head: {tilt_deg: 5}
