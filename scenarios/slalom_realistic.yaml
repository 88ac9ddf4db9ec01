# The paper's slalom (scenarios/slalom.yaml) with every realism switch of issue 12 on: the walk's
# (feet land off by a few mm and degrees, step lengths are biased per episode, turns in place
# slip on the carpet), the latencies (camera frames arrive 3 ticks late, servo commands one tick
# late; sources: docs/walk_realism.md) and the camera's (shading, noise, exposure, lens, blur;
# docs/camera_realism.md; the agent then uses the lighting-robust colour table). The agent's
# odometry drifts from the truth.
# Frame: robot start at the origin facing +x, goal at (3, 0) m.
name: slalom_realistic
description: "The slalom with walk, latency and camera realism on"
fidelity: kinematic
walk_realism: realistic
latency: realistic
camera: realistic
goal: [3.0, 0.0]
default_start: center
starts:
  center: {at: [0.0, 0.0], heading_deg: 0}
  left: {at: [0.0, 0.8], heading_deg: 0}
  right: {at: [0.0, -0.8], heading_deg: 0}
field:
  centre: [1.5, 0.0]   # 9 x 6 m KidSize field around the course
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
ball: {present: false}
episode:
  duration_s: 60
  goal_tolerance_m: 0.25
  stop_on_collision: true
  stuck: {enabled: true, progress_m: 0.1, window_s: 5.0}
agent:
  planner: go_to_goal
  yaw_source: imu
  head: {tilt_deg: 5}
