#pragma once
// When to decide in a cycle. Pure logic driven by timestamps (milliseconds on any monotonic
// clock), so it is tested with synthetic times. Synch mode: decide on (think). Normal mode:
// decide as soon as the cycle's see arrives, or at a deadline after sense_body when no see is
// due or the due see does not come. In protocol 18+ the see is synchronous: it follows
// sense_body every 1/2/3 steps by view width, so the next see is predicted from a per-player
// step counter that is re-anchored on every see (the server's own counter rule), and the wait
// for a due see adapts to the observed see delays.
#include <optional>

#include <fullback/sdk/types.h>

namespace fullback::agent {

struct TimingConfig {
  bool synch_mode = false;
  double simulator_step_ms = 100;
  double initial_see_wait_ms = 20;  ///< wait for a due see before the delays are known
  double min_see_wait_ms = 4;
  double max_see_wait_ms = 50;
  double no_see_wait_ms = 0;        ///< decide right away (after draining) when no see is due
  double late_margin_ms = 15;       ///< a decision later than step - margin after sense_body is late
  double synch_late_ms = 1000;      ///< synch mode: the server stops waiting after 1250 ms
};

/// Why a decision was (or is to be) taken.
enum class DecisionTrigger : unsigned char { None, Think, See, Deadline };

class DecisionTiming {
 public:
  explicit DecisionTiming(const TimingConfig& cfg = {});

  /// Switches the mode, keeping the counts (e.g. a (think) after a reconnect, which resends
  /// no server_param, shows the server runs in synch mode).
  void set_synch_mode(bool synch) { cfg_.synch_mode = synch; }
  bool synch_mode() const { return cfg_.synch_mode; }

  /// A sense_body started a new simulation step (each sense_body is a step, also when the
  /// cycle number is frozen in stoppages). `width` is the view width the message reports.
  void on_sense_body(int time, ViewWidth width, double now_ms);
  /// A see arrived. Returns true when the loop should decide now (normal mode, current step).
  bool on_see(int time, double now_ms);
  /// (think) arrived (synch mode). Returns true when a decision is due (not yet decided).
  bool on_think(double now_ms);

  /// Normal mode: the time by which to decide if no see arrives; nullopt when nothing is
  /// pending (synch mode, no sense_body yet, or already decided in this step).
  std::optional<double> deadline_ms() const;
  /// Normal mode: true when the deadline has passed and no decision was made in this step.
  bool deadline_reached(double now_ms) const;

  /// Records that the decision of the current step was taken (sent) at `now_ms`.
  void on_decided(double now_ms, DecisionTrigger trigger);
  /// True while a decision is owed for the current step.
  bool pending() const { return has_step_ && !decided_; }

  bool see_expected() const { return see_expected_; }
  double see_wait_ms() const { return see_wait_ms_; }
  int current_time() const { return time_; }

  /// How long after its sense_body (normal mode) or (think) (synch mode) the last decision came.
  double last_decision_delay_ms() const { return last_delay_ms_; }
  int decisions() const { return decisions_; }
  int missed() const { return missed_; }          ///< steps without a decision, skipped cycles
  int late() const { return late_; }              ///< decisions too late for the step
  int late_sees() const { return late_sees_; }    ///< sees that came after the deadline decision
  int unexpected_sees() const { return unexpected_sees_; }

 private:
  void learn_see_delay(double delay_ms);

  TimingConfig cfg_;
  bool has_step_ = false;
  bool decided_ = false;
  int time_ = -1;
  int last_decision_time_ = -1;
  double sense_at_ms_ = 0;
  double think_at_ms_ = 0;
  double last_delay_ms_ = 0;
  ViewWidth width_ = ViewWidth::Normal;
  int steps_since_see_ = 0;
  bool see_anchored_ = false;   ///< a see was observed, so the counter phase is known
  bool see_expected_ = true;
  bool see_this_step_ = false;
  double see_wait_ms_;
  double delay_mean_ = 0;
  double delay_dev_ = 0;
  int delay_samples_ = 0;
  int decisions_ = 0;
  int missed_ = 0;
  int late_ = 0;
  int late_sees_ = 0;
  int unexpected_sees_ = 0;
};

}  // namespace fullback::agent
