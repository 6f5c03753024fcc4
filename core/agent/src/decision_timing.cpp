#include <fullback/agent/decision_timing.h>

#include <algorithm>
#include <cmath>

namespace fullback::agent {

DecisionTiming::DecisionTiming(const TimingConfig& cfg) : cfg_(cfg), see_wait_ms_(cfg.initial_see_wait_ms) {}

void DecisionTiming::on_sense_body(int time, ViewWidth width, double now_ms) {
  if (has_step_) {
    if (!decided_) ++missed_;                       // the previous step went without a decision
    if (time > time_ + 1) missed_ += time - time_ - 1;  // whole steps never seen
  }
  has_step_ = true;
  decided_ = false;
  see_this_step_ = false;
  time_ = time;
  sense_at_ms_ = now_ms;
  width_ = width;
  ++steps_since_see_;
  // Until the first see fixes the counter phase, expect one every step and learn the delay.
  see_expected_ = !see_anchored_ || steps_since_see_ >= see_period_cycles(width_);
}

bool DecisionTiming::on_see(int time, double now_ms) {
  const bool current = has_step_ && time == time_ && !see_this_step_;
  steps_since_see_ = 0;
  see_anchored_ = true;
  if (!current) return false;                       // before the first step, stale, or a repeat
  see_this_step_ = true;
  const double delay = now_ms - sense_at_ms_;
  if (!see_expected_) ++unexpected_sees_;
  if (decided_) {
    ++late_sees_;
    learn_see_delay(delay);
    // The see came after we gave up on it: wait at least that long next time (bounded).
    see_wait_ms_ = std::clamp(std::max(see_wait_ms_, delay * 1.25 + 2.0), cfg_.min_see_wait_ms, cfg_.max_see_wait_ms);
    return false;
  }
  learn_see_delay(delay);
  return !cfg_.synch_mode;
}

void DecisionTiming::learn_see_delay(double delay_ms) {
  if (delay_ms < 0) delay_ms = 0;
  if (delay_samples_ == 0) {
    delay_mean_ = delay_ms;
    delay_dev_ = delay_ms / 2;
  } else {
    const double err = delay_ms - delay_mean_;
    delay_mean_ += 0.125 * err;
    delay_dev_ += 0.25 * (std::fabs(err) - delay_dev_);
  }
  ++delay_samples_;
  // Mean plus four deviations covers nearly every see; bounded so a stall cannot make us late.
  see_wait_ms_ = std::clamp(delay_mean_ + 4.0 * delay_dev_ + 2.0, cfg_.min_see_wait_ms, cfg_.max_see_wait_ms);
}

bool DecisionTiming::on_think(double now_ms) {
  think_at_ms_ = now_ms;
  if (!has_step_) {
    // (think) without a sense_body (e.g. right after connecting): still a step to answer.
    has_step_ = true;
    decided_ = false;
    sense_at_ms_ = now_ms;
  }
  return !decided_;
}

std::optional<double> DecisionTiming::deadline_ms() const {
  if (cfg_.synch_mode || !pending()) return std::nullopt;
  return sense_at_ms_ + (see_expected_ ? see_wait_ms_ : cfg_.no_see_wait_ms);
}

bool DecisionTiming::deadline_reached(double now_ms) const {
  const auto d = deadline_ms();
  return d && now_ms >= *d;
}

void DecisionTiming::on_decided(double now_ms, DecisionTrigger /*trigger*/) {
  if (!has_step_ || decided_) return;
  decided_ = true;
  ++decisions_;
  last_decision_time_ = time_;
  last_delay_ms_ = now_ms - (cfg_.synch_mode ? think_at_ms_ : sense_at_ms_);
  if (last_delay_ms_ > (cfg_.synch_mode ? cfg_.synch_late_ms : cfg_.simulator_step_ms - cfg_.late_margin_ms)) ++late_;
}

}  // namespace fullback::agent
