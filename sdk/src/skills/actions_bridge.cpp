#include <fullback/sdk/skills/actions_bridge.h>

#include <variant>

namespace fullback::skills {

bool forward_body(const CommandSet& cmd, Actions& act) {
  if (act.has_body()) return false;
  if (const auto* d = std::get_if<Dash>(&cmd.body)) return act.dash(d->power, d->dir);
  if (const auto* t = std::get_if<Turn>(&cmd.body)) return act.turn(t->moment);
  if (const auto* k = std::get_if<Kick>(&cmd.body)) return act.kick(k->power, k->dir);
  if (const auto* t = std::get_if<Tackle>(&cmd.body)) return act.tackle(t->dir, t->foul.value_or(false));
  if (const auto* c = std::get_if<Catch>(&cmd.body)) return act.catch_ball(c->dir);
  if (const auto* m = std::get_if<Move>(&cmd.body)) return act.move(Vec2{m->x, m->y});
  return false;
}

}  // namespace fullback::skills
