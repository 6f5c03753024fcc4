#include <fullback/agent/command_legalizer.h>

#include <cmath>
#include <variant>

namespace fullback::agent {
namespace {

bool finite(double v) { return std::isfinite(v); }

void clip(double& v, double lo, double hi, LegalityReport& r) {
  if (v < lo) { v = lo; ++r.clipped; }
  else if (v > hi) { v = hi; ++r.clipped; }
}

/// Clips both legs; false when the dash has no usable leg.
bool legal_bipedal(BipedalDash& d, const protocol::CommandLimits& lim, LegalityReport& r) {
  for (auto* leg : {&d.left, &d.right}) {
    if (!*leg) continue;
    if (!finite((*leg)->power) || !finite((*leg)->dir)) { leg->reset(); ++r.dropped; continue; }
    clip((*leg)->power, lim.min_dash_power, lim.max_dash_power, r);
    clip((*leg)->dir, lim.min_dash_angle, lim.max_dash_angle, r);
  }
  return d.left || d.right;
}

struct BodyLegalizer {
  const LegalityContext& ctx;
  LegalityReport& r;
  bool operator()(std::monostate&) const { return true; }
  bool operator()(Dash& d) const {
    if (!finite(d.power) || !finite(d.dir)) return false;
    clip(d.power, ctx.limits.min_dash_power, ctx.limits.max_dash_power, r);
    clip(d.dir, ctx.limits.min_dash_angle, ctx.limits.max_dash_angle, r);
    return true;
  }
  bool operator()(BipedalDash& d) const { return legal_bipedal(d, ctx.limits, r); }
  bool operator()(Turn& t) const {
    if (!finite(t.moment)) return false;
    clip(t.moment, ctx.limits.minmoment, ctx.limits.maxmoment, r);
    return true;
  }
  bool operator()(Kick& k) const {
    if (!finite(k.power) || !finite(k.dir)) return false;
    clip(k.power, ctx.limits.minpower, ctx.limits.maxpower, r);
    clip(k.dir, ctx.limits.minmoment, ctx.limits.maxmoment, r);
    return true;
  }
  bool operator()(Tackle& t) const {
    if (!finite(t.dir)) return false;
    clip(t.dir, -180.0, 180.0, r);
    return true;
  }
  bool operator()(Catch& c) const {
    if (!ctx.goalie || !finite(c.dir)) return false;  // a field player's catch does nothing
    clip(c.dir, ctx.limits.min_catch_angle, ctx.limits.max_catch_angle, r);
    return true;
  }
  bool operator()(Move& m) const { return finite(m.x) && finite(m.y); }
};

}  // namespace

protocol::CommandLimits limits_from(const ServerParams& sp) {
  protocol::CommandLimits l;
  l.min_dash_power = sp.min_dash_power;
  l.max_dash_power = sp.max_dash_power;
  l.min_dash_angle = sp.min_dash_angle;
  l.max_dash_angle = sp.max_dash_angle;
  l.minpower = sp.minpower;
  l.maxpower = sp.maxpower;
  l.minmoment = sp.minmoment;
  l.maxmoment = sp.maxmoment;
  l.minneckmoment = sp.minneckmoment;
  l.maxneckmoment = sp.maxneckmoment;
  l.min_catch_angle = sp.min_catch_angle;
  l.max_catch_angle = sp.max_catch_angle;
  l.say_msg_size = sp.say_msg_size;
  return l;
}

bool sayable(std::string_view text, int say_msg_size) {
  if (text.empty() || static_cast<int>(text.size()) > say_msg_size) return false;
  for (char c : text) {
    const bool ok = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                    c == '(' || c == ')' || c == '.' || c == '+' || c == '*' || c == '/' || c == '?' ||
                    c == '<' || c == '>' || c == '_' || c == ' ' || c == '-';
    if (!ok) return false;
  }
  return true;
}

LegalityReport legalize(CommandSet& cmds, const LegalityContext& ctx) {
  LegalityReport r;
  if (cmds.has_body()) {
    if (ctx.frozen || !std::visit(BodyLegalizer{ctx, r}, cmds.body)) {
      cmds.body = std::monostate{};
      ++r.dropped;
    }
  }
  if (cmds.leg_dash_after_kick) {
    const bool after_kick = std::holds_alternative<Kick>(cmds.body) || std::holds_alternative<Catch>(cmds.body);
    if (ctx.frozen || !legal_bipedal(*cmds.leg_dash_after_kick, ctx.limits, r)) {
      cmds.leg_dash_after_kick.reset();
      ++r.dropped;
    } else if (!cmds.has_body()) {
      cmds.body = *cmds.leg_dash_after_kick;  // nothing to follow: it is the body command itself
      cmds.leg_dash_after_kick.reset();
    } else if (!after_kick || ctx.protocol_version < 18) {
      cmds.leg_dash_after_kick.reset();       // the server would ignore it: one body command only
      ++r.dropped;
    }
  }
  if (cmds.turn_neck) {
    if (!finite(cmds.turn_neck->moment)) { cmds.turn_neck.reset(); ++r.dropped; }
    else clip(cmds.turn_neck->moment, ctx.limits.minneckmoment, ctx.limits.maxneckmoment, r);
  }
  if (cmds.change_view && cmds.change_view->quality) {
    // Protocol 18+ vision is synchronous: only high quality exists, `low` is refused.
    if (ctx.protocol_version >= 18) {
      cmds.change_view->quality.reset();
      ++r.clipped;
    }
  }
  if (cmds.change_focus && (!finite(cmds.change_focus->ddist) || !finite(cmds.change_focus->ddir))) {
    cmds.change_focus.reset();
    ++r.dropped;
  }
  if (cmds.say && !sayable(cmds.say->message.view(), ctx.limits.say_msg_size)) {
    cmds.say.reset();
    ++r.dropped;
  }
  if (auto* p = std::get_if<PointTo>(&cmds.arm)) {
    if (ctx.arm_movable > 0 || !finite(p->dist) || !finite(p->dir)) { cmds.arm = std::monostate{}; ++r.dropped; }
    else clip(p->dir, -180.0, 180.0, r);
  } else if (std::holds_alternative<PointToOff>(cmds.arm) && ctx.arm_movable > 0) {
    cmds.arm = std::monostate{};
    ++r.dropped;
  }
  if (auto* a = std::get_if<AttentionTo>(&cmds.attention)) {
    if (a->unum < 1 || a->unum > 11 || (a->our_team && a->unum == ctx.self_unum)) {
      cmds.attention = std::monostate{};
      ++r.dropped;
    }
  }
  return r;
}

}  // namespace fullback::agent
