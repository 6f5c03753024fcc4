#pragma once
// The server's substitution rules for one team, kept on the coach's side so that it only asks
// for changes the server will accept (rcssserver 19, OnlineCoach::change_player_type):
//  * never in play_on, nor once normal and extra time are over (penalty shoot-outs);
//  * after the first kick-off at most subs_max substitutions (before it, any number);
//  * after the first kick-off a type may be used at most pt_max times in the game, counting the
//    players that had it at kick-off ("no_left_of_that_type");
//  * at most pt_max players of one type on the field at a time ("max_of_that_type_on_field");
//  * type 0 is exempt from both type limits only when allow_mult_default_type is set.
// Players the coach never changed count as no type until the kick-off assignment.
#include <array>
#include <string_view>

#include <fullback/coach/type_choice.h>
#include <fullback/sdk/params.h>
#include <fullback/sdk/types.h>

namespace fullback::coach {

enum class Refusal : std::uint8_t {
  None, PlayOn, TimeUp, NoSubsLeft, OutOfRange, NoneLeftOfType, NoSuchPlayer, MaxOnField,
};
/// The server's reply text for a refusal, e.g. "no_subs_left".
std::string_view refusal_name(Refusal r);
/// The refusal a server warning/error token stands for; None when it is not one of them.
Refusal refusal_from_reply(std::string_view what);

class SubstitutionLedger {
 public:
  void set_params(const ServerParams& server, const PlayerParams& player, int type_count);

  /// A player of our team is on the field (seen in see_global) or not.
  void set_present(int unum, bool present);
  bool present(int unum) const { return valid(unum) && present_[static_cast<std::size_t>(unum)]; }
  /// The server told us the player's type: (change_player_type UNUM TYPE), after our request or
  /// the kick-off assignment. Substitutions after the first kick-off count against the limits.
  void on_type_changed(int unum, int type, int time);
  /// Called with every cycle's time; the first time > 0 freezes the kick-off type counts.
  void on_time(int time);

  /// Why the server would refuse (change_player_type unum type) now; None if it would accept.
  Refusal check(int unum, int type, PlayMode mode, int time) const;
  /// The types `unum` could be changed to now, as a budget for choose_type.
  TypeBudget budget_for(int unum, PlayMode mode, int time) const;
  /// The types still free for a whole-team plan before the first kick-off (players not yet
  /// changed hold none): pt_max each, type 0 unlimited with allow_mult_default_type.
  TypeBudget first_budget() const;

  int type_of(int unum) const { return valid(unum) ? type_[static_cast<std::size_t>(unum)] : -1; }
  bool substituted(int unum) const { return valid(unum) && substituted_[static_cast<std::size_t>(unum)]; }
  int subs_used() const { return subs_used_; }
  int subs_left() const { return subs_max_ - subs_used_; }
  bool kicked_off() const { return kicked_off_; }
  int type_count() const { return type_count_; }

 private:
  static bool valid(int unum) { return unum >= 1 && unum <= 11; }
  bool unlimited(int type) const { return type == 0 && allow_mult_default_; }
  int on_field(int type) const;

  int type_count_ = 1;
  int pt_max_ = 1;
  int subs_max_ = 3;
  bool allow_mult_default_ = false;
  int last_cycle_ = -1;          ///< no substitutions from this cycle on; -1 = no limit
  bool kicked_off_ = false;
  int subs_used_ = 0;
  std::array<int, 12> type_{};   ///< current type (0 until told otherwise)
  std::array<bool, 12> substituted_{};
  std::array<bool, 12> present_{};
  std::array<int, kMaxPlayerTypes> used_{};  ///< uses in the game, from the first kick-off on
};

}  // namespace fullback::coach
