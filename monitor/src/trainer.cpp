// Colour-table training for the monitor (see trainer.hpp).
#include "turf/monitor/trainer.hpp"

#include <stdexcept>

#include "turf/perception/color_training.hpp"

namespace turf::monitor {
namespace {

/// Table index of pixel (col, row): its Y with its pair's U and V.
std::uint32_t pixelIndex(const hal::CameraFrame& f, int col, int row) {
  const std::uint8_t* p = f.yuyv.data() + (static_cast<std::size_t>(row) * f.width + col) * 2;
  const std::uint8_t* pair =
      f.yuyv.data() + (static_cast<std::size_t>(row) * f.width + (col & ~1)) * 2;
  return perception::ColorTable::index(p[0], pair[1], pair[3]);
}

}  // namespace

TableTrainer::TableTrainer(const perception::ColorTable& base) {
  state_.base = std::make_shared<const perception::ColorTable>(base);
  table_ = state_.base;
}

int TableTrainer::click(const TrainClick& c) {
  if (!c.frame || !c.frame->wellFormed()) throw std::invalid_argument("no usable camera frame");
  const auto region = perception::growRegion(*c.frame, c.col, c.row, c.threshold);
  if (region.empty()) return 0;
  undo_.push_back(state_);
  state_.clicks.push_back(c);
  rebuild();
  return static_cast<int>(region.size());
}

bool TableTrainer::undo() {
  if (undo_.empty()) return false;
  state_ = std::move(undo_.back());
  undo_.pop_back();
  rebuild();
  return true;
}

void TableTrainer::load(const perception::ColorTable& table) {
  undo_.push_back(state_);
  state_.base = std::make_shared<const perception::ColorTable>(table);
  state_.clicks.clear();
  rebuild();
}

void TableTrainer::rebuild() {
  if (state_.clicks.empty()) {
    table_ = state_.base;
    return;
  }
  perception::ColorTrainingParams params;
  params.rebuild_after_click = false;
  perception::ColorTrainer trainer(params);
  std::vector<std::vector<perception::PixelPos>> regions;
  for (const TrainClick& c : state_.clicks) {
    regions.push_back(perception::growRegion(*c.frame, c.col, c.row, c.threshold));
    trainer.addPixels(*c.frame, regions.back(), c.class_bit, c.positive);
  }
  trainer.rebuild();
  auto table = std::make_shared<perception::ColorTable>(*state_.base);
  const perception::ColorTable& trained = trainer.table();
  for (std::size_t i = 0; i < perception::ColorTable::kSize; ++i)
    if (trained[i] != 0) (*table)[i] = trained[i];
  for (std::size_t k = 0; k < state_.clicks.size(); ++k) {
    const TrainClick& c = state_.clicks[k];
    if (c.positive) continue;
    for (const auto& p : regions[k])
      (*table)[pixelIndex(*c.frame, p.col, p.row)] &= static_cast<std::uint8_t>(~c.class_bit);
  }
  table_ = std::move(table);
}

}  // namespace turf::monitor
