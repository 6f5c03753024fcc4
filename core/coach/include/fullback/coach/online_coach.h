#pragma once
// The online coach's decisions, free of sockets: fed with decoded server messages, it says which
// (change_player_type UNUM TYPE) to send and reports, one line per change, what the server made
// of them. Before the first kick-off it gives every player the type its role wants (whole-team
// plan, see type_choice.h); after it, at goals and half time, it replaces tired players (metres
// run since their last change, from see_global) with the best type still allowed, within
// subs_max / pt_max (substitution_ledger.h). Bad or unexpected messages are ignored.
#include <array>
#include <deque>
#include <string>
#include <vector>

#include <fullback/coach/coach_settings.h>
#include <fullback/coach/substitution_ledger.h>
#include <fullback/coach/type_profile.h>
#include <fullback/protocol/decoder.h>

namespace fullback::coach {

struct TypeRequest {
  int unum = 0;
  int type = 0;
  bool tired = false;   ///< a substitution of a tired player (else the first assignment)
};

class OnlineCoach {
 public:
  explicit OnlineCoach(CoachSettings settings);

  /// Feeds the message the decoder just decoded (its type as returned by decode()).
  void on_message(protocol::MessageType type, const protocol::Decoder& decoder);
  /// The changes to ask for now; each one is also queued as waiting for the server's reply.
  std::vector<TypeRequest> decide();
  /// (change_player_type UNUM TYPE) for a request.
  static std::string command(const TypeRequest& r);

  /// Log lines since the last call: one per answered request ("... accepted" / "... refused").
  std::vector<std::string> take_lines();

  bool ready() const { return side_ != Side::Neutral && types_known_; }
  bool game_over() const { return game_over_; }
  Side side() const { return side_; }
  int time() const { return time_; }
  PlayMode play_mode() const { return mode_; }
  const SubstitutionLedger& ledger() const { return ledger_; }
  /// The first-assignment plan by shirt number (-1 = none); valid once ready().
  const std::array<int, 12>& plan() const { return plan_; }
  const std::vector<TypeProfile>& profiles() const { return profiles_; }
  double distance_run(int unum) const { return unum >= 1 && unum <= 11 ? run_[static_cast<std::size_t>(unum)] : 0; }
  int accepted() const { return accepted_; }
  int refused() const { return refused_; }

 private:
  void on_types_complete();
  void on_see_global(const protocol::SeeGlobalMessage& m);
  void on_answer(bool ok, std::string_view what, std::string_view rest);
  void apply_type(int unum, int type);
  bool pending_for(int unum) const;
  bool tired_stoppage() const;
  std::string describe(const TypeRequest& r) const;

  CoachSettings s_;
  Side side_ = Side::Neutral;
  ServerParams server_;
  PlayerParams player_;
  std::array<PlayerType, kMaxPlayerTypes> types_{};
  std::array<bool, kMaxPlayerTypes> type_seen_{};
  bool types_known_ = false;
  std::vector<TypeProfile> profiles_;
  SubstitutionLedger ledger_;
  std::array<int, 12> plan_{};
  std::array<bool, 12> gave_up_{};     ///< first assignment refused for good
  std::array<bool, 12> absent_{};      ///< no_such_player before any see_global
  bool seen_global_ = false;
  int time_ = 0;
  PlayMode mode_ = PlayMode::BeforeKickOff;
  bool game_over_ = false;
  std::array<double, 12> run_{};       ///< metres run since the last change
  std::array<double, 12> last_x_{}, last_y_{};
  std::array<int, 12> last_seen_{};    ///< see_global time of last_x_/last_y_; -1 = none
  int tired_tried_at_ = -1;            ///< the stoppage (time) already used for tired changes
  std::deque<TypeRequest> pending_;
  std::vector<std::string> lines_;
  int accepted_ = 0, refused_ = 0;
};

}  // namespace fullback::coach
