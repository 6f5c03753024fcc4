#pragma once
// Hearing (docs/physics.md §11, docs/protocol.md §6.3): says are held until the next cycle and
// then delivered within audio_cut_dist, one full message per team and cycle from each
// listener's capacity, attentionto first, the rest in random order; the trainer's says and the
// online coaches' messages (after clang_mess_delay in play_on) go out at the same time.
#include <array>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/sdk/params.h>
#include <fullback/sim/server/text_buffer.h>

#include "client.h"

namespace fullback::sim::server {

class ServerCore;

class Hearing {
 public:
  Hearing();

  /// A player slot (re)joins: full capacity.
  void reset_capacity(int slot, int hear_max);
  /// Once per step: every capacity grows by hear_inc up to hear_max.
  void refill(const ServerParams& sp);

  void add_say(int speaker_slot, std::string_view text);
  void add_trainer_say(std::string_view text);
  /// An online coach's message for team 0 (left) / 1 (right), due at step `deliver_at`.
  void add_coach_message(int team, int deliver_at, int clang_version, std::string_view text);

  /// Sends what is due to every client and forgets it.
  void deliver(ServerCore& core);

 private:
  struct PendingSay {
    int speaker = -1;  ///< player slot
    FixedText<128> text;
  };
  struct CoachMessage {
    int team;
    int deliver_at;  ///< step count: time stands still outside play_on
    int version;
    std::string text;
  };
  void deliver_to_player(ServerCore& core, Client& c);
  void deliver_player_says(ServerCore& core, Client& c);
  void deliver_to_observer(ServerCore& core, Client& c);

  std::vector<PendingSay> says_;
  std::vector<std::string> trainer_says_;
  std::vector<CoachMessage> coach_messages_;
  std::array<std::array<int, 2>, kPlayerSlots> capacity_{};  ///< per listener slot [our, opp]
  std::vector<int> order_;                                     ///< reused shuffle buffer
};

}  // namespace fullback::sim::server
