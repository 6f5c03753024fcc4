// The generator list the search runs at each node.
#include <fullback/kick_chain/generators.h>

namespace fullback::kick_chain {

void generate_all(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out) {
  generate_shoot(sc, cfg, s, depth, out);
  generate_passes(sc, cfg, s, depth, out);
  generate_crosses(sc, cfg, s, depth, out);
  generate_dribbles(sc, cfg, s, depth, out);
  generate_hold(sc, cfg, s, depth, out);
}

KickDescription kick_description(ActionKind k) {
  switch (k) {
    case ActionKind::Hold: return KickDescription::Hold;
    case ActionKind::Dribble: return KickDescription::Dribble;
    case ActionKind::DirectPass: return KickDescription::DirectPass;
    case ActionKind::LeadPass: return KickDescription::LeadPass;
    case ActionKind::ThroughPass: return KickDescription::ThroughPass;
    case ActionKind::Cross: return KickDescription::Cross;
    case ActionKind::Shoot: return KickDescription::Shoot;
  }
  return KickDescription::None;
}

}  // namespace fullback::kick_chain

namespace fullback::kick_chain {

const char* action_kind_name(ActionKind k) {
  switch (k) {
    case ActionKind::Hold: return "hold";
    case ActionKind::Dribble: return "dribble";
    case ActionKind::DirectPass: return "direct pass";
    case ActionKind::LeadPass: return "lead pass";
    case ActionKind::ThroughPass: return "through pass";
    case ActionKind::Cross: return "cross";
    case ActionKind::Shoot: return "shoot";
  }
  return "?";
}

}  // namespace fullback::kick_chain
