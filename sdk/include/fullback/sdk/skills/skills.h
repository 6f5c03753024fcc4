#pragma once
// All skills in one include. Every skill is a pure function (or, for the intercept table, a
// plain value) over a const WorldState& that writes at most one body command into a CommandSet&;
// nothing is global, cached or allocated per call.
//
//   physics.h         closed-form rcssserver 19 physics: inertia, ball travel, kick rate, dash
//                     accel with effort and direction rate, turn inertia, tackle and catch odds
//   context.h         parameter / type accessors and penalty-area tests shared by the skills
//   turn_to.h         turn_to_angle / turn_to_point (inertia-aware moment)
//   go_to_point.h     turn or dash (forward, sideways, backwards) to a point, stamina-aware
//   smart_kick.h      1-3 kicks to a target velocity, clear of the body and of opponents
//   hold_ball.h       one kick that keeps the ball away from the nearest opponents
//   dribble.h         kick ahead + dashes (optionally a v19 leg dash in the kick cycle)
//   self_intercept.h  earliest ball-control step of self and this cycle's command
//   intercept_table.h steps of every known player, fastest / second fastest per side
//   tackle.h          tackle probability and the direction towards a target
//   goalie_catch.h    catch when catchable in the own penalty area
//   actions_bridge.h  forward a skill's body command into a behaviour's Actions
#include <fullback/sdk/skills/actions_bridge.h>
#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/dribble.h>
#include <fullback/sdk/skills/go_to_point.h>
#include <fullback/sdk/skills/goalie_catch.h>
#include <fullback/sdk/skills/hold_ball.h>
#include <fullback/sdk/skills/intercept_table.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/skills/self_intercept.h>
#include <fullback/sdk/skills/smart_kick.h>
#include <fullback/sdk/skills/tackle.h>
#include <fullback/sdk/skills/turn_to.h>
