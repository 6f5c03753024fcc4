#include <fullback/wm_accuracy/replayer.h>

namespace fullback::wm_accuracy {

Replayer::Replayer(const Transcript& t) : t_(&t), wm_(t.params), fwm_(t.params) {
  wm_.set_identity(t.side, t.unum, t.goalie, t.team_name);
  fwm_.set_identity(t.side, t.unum, t.goalie, t.team_name);
}

bool Replayer::step() {
  if (next_ >= t_->cycles.size()) return false;
  const CycleInput& c = t_->cycles[next_++];
  for (const auto& m : c.type_changes) wm_.update_change_player_type(m);
  wm_.update_sense_body(c.sense_body, c.last_sent);
  if (c.has_see) wm_.update_see(c.see);
  if (c.has_fullstate) fwm_.update_fullstate(c.fullstate);
  for (const auto& h : c.hears) {
    wm_.update_hear(h);
    fwm_.update_hear(h);
  }
  wm_.prepare_decision();
  if (fwm_.has_data()) fwm_.prepare_decision();
  return true;
}

}  // namespace fullback::wm_accuracy
