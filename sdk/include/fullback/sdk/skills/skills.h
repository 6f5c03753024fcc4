#pragma once
// All skills in one include.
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
