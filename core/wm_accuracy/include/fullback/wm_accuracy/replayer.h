#pragma once
// Drives a WorldModel and a FullstateWorldModel through a decoded transcript, one cycle per
// step(): type changes, sense_body (with last cycle's commands), see, fullstate, hears, then
// prepare_decision on both.
#include <cstddef>

#include <fullback/wm_accuracy/transcript.h>
#include <fullback/world/fullstate_world_model.h>
#include <fullback/world/world_model.h>

namespace fullback::wm_accuracy {

class Replayer {
 public:
  explicit Replayer(const Transcript& t);
  /// Processes the next cycle; false when the transcript is exhausted.
  bool step();
  const CycleInput& cycle() const { return t_->cycles[next_ - 1]; }
  const world::WorldModel& wm() const { return wm_; }
  const world::FullstateWorldModel& fwm() const { return fwm_; }
  std::size_t cycles_done() const { return next_; }

 private:
  const Transcript* t_;
  world::WorldModel wm_;
  world::FullstateWorldModel fwm_;
  std::size_t next_ = 0;
};

}  // namespace fullback::wm_accuracy
