// The monitor's colour-table trainer (issue 14 item 3; the paper's Fig. 3 tool in the browser),
// on top of perception's ColorTrainer (color_training.hpp): the robot's table in use is the base;
// every click grows a region (threshold per click) and adds it as positive or negative examples
// of one class. The table = the base, where the trainer labels a bin that bin takes the trained
// class, and a negative click also removes its class from the bins of its region's pixels (so a
// person can take a wrong colour out of the shipped table). Undo takes back the last click or
// load. Not thread-safe (the server locks it).
#pragma once

#include <memory>
#include <vector>

#include "turf/hal/types.hpp"
#include "turf/perception/color_table.hpp"

namespace turf::monitor {

/// One training click.
struct TrainClick {
  std::shared_ptr<const hal::CameraFrame> frame;  ///< the frame clicked on
  int col = 0;                                    ///< pixel column
  int row = 0;                                    ///< pixel row
  int threshold = 14;                             ///< region-grow tolerance, 0..128
  std::uint8_t class_bit = 0;                     ///< a perception::color bit
  bool positive = true;                           ///< positive or negative example
};

/// Trainer state of one robot.
class TableTrainer {
 public:
  /// Trainer whose base is `base` (the robot's table in use).
  explicit TableTrainer(const perception::ColorTable& base);
  /// Adds a click and rebuilds; returns the region size in pixels (0 outside the frame: nothing
  /// is added). Throws std::invalid_argument for a threshold outside 0..128 or a bad frame.
  int click(const TrainClick& c);
  /// Takes back the last click or load; false when there is nothing to undo.
  bool undo();
  /// A new base (a loaded table); clicks start over. Undoable.
  void load(const perception::ColorTable& table);
  /// The table now.
  const perception::ColorTable& table() const { return *table_; }
  /// The table now, shared (handed to the agent).
  std::shared_ptr<const perception::ColorTable> shared() const { return table_; }
  /// Clicks on the current base.
  std::size_t clicks() const { return state_.clicks.size(); }
  /// Steps undo() can take back.
  std::size_t undoDepth() const { return undo_.size(); }

 private:
  struct State {
    std::shared_ptr<const perception::ColorTable> base;
    std::vector<TrainClick> clicks;
  };
  void rebuild();

  State state_;
  std::vector<State> undo_;
  std::shared_ptr<const perception::ColorTable> table_;
};

}  // namespace turf::monitor
