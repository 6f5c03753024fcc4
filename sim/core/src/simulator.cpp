#include <fullback/sim/simulator.h>

namespace fullback::sim {

Simulator::Simulator(GameParams params, SimulatorOptions options)
    : params_(std::make_shared<const GameParams>(std::move(params))), options_(options), rng_(options.seed) {
  messages_.reserve(16);
}

bool Simulator::add_player(Side, int, bool) { return false; }
void Simulator::remove_player(Side, int) {}
CommandResult Simulator::apply(Side, int, const CommandSet&) { return CommandResult::Ignored; }
CommandResult Simulator::apply_body(Side, int, const BodyCommand&) { return CommandResult::Ignored; }
CommandResult Simulator::turn_neck(Side, int, const TurnNeck&) { return CommandResult::Ignored; }
CommandResult Simulator::change_view(Side, int, const ChangeView&) { return CommandResult::Ignored; }
CommandResult Simulator::change_focus(Side, int, const ChangeFocus&) { return CommandResult::Ignored; }
CommandResult Simulator::point_to(Side, int, const ArmCommand&) { return CommandResult::Ignored; }
CommandResult Simulator::count_say(Side, int) { return CommandResult::Ignored; }
void Simulator::step() {}
void Simulator::kick_off() {}
void Simulator::change_mode(PlayMode) {}
void Simulator::move_ball(Vec2, Vec2) {}
void Simulator::move_player(Side, int, Vec2, std::optional<double>, std::optional<Vec2>) {}
void Simulator::recover() {}
bool Simulator::change_player_type(Side, int, int) { return false; }
void generate_player_types(GameParams&, std::uint64_t) {}

}  // namespace fullback::sim
