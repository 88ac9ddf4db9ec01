// Stuck detection for reactive planners (paper sec. VII.B: the robot "stuck at an impasse";
// the seed had none, only a 5 s avoid timeout). Stuck = the distance to the goal has not
// improved by `min_progress_m` within `window_s`, like nav2's SimpleProgressChecker scaled to
// humanoid speed. Uses the robot clock passed in (no wall clock).
#pragma once

namespace turf::planning {

/// Parameters of the stuck detector.
struct StuckParams {
  double min_progress_m = 0.1;  ///< improvement toward the goal that counts as progress
  double window_s = 5.0;        ///< time allowed without progress
};

/// Tracks progress toward a goal. One owner; not thread-safe.
class StuckDetector {
 public:
  /// Detector with the given parameters.
  explicit StuckDetector(const StuckParams& params = {}) : params_(params) {}
  /// Feeds the distance to the goal (m) at time `time_s`; returns true while stuck.
  bool update(double time_s, double distance_to_goal_m);
  /// True when the last update() found no progress within the window.
  bool stuck() const { return stuck_; }
  /// Seconds since the last progress (0 before the first update).
  double secondsWithoutProgress() const { return since_s_; }
  /// Starts over (e.g. for a new goal).
  void reset();

 private:
  StuckParams params_;
  bool started_ = false;
  bool stuck_ = false;
  double reference_distance_m_ = 0.0;
  double reference_time_s_ = 0.0;
  double since_s_ = 0.0;
};

}  // namespace turf::planning
