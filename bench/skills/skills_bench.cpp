// Skills hot paths: the intercept table for 22 players, the self intercept and smart kick.
#include <fullback/sdk/skills/intercept_table.h>
#include <fullback/sdk/skills/self_intercept.h>
#include <fullback/sdk/skills/smart_kick.h>

#include <benchmark/benchmark.h>

#include <random>

namespace fullback::skills {
namespace {

struct World {
  GameParams gp;
  WorldState ws;
  World() {
    ws.valid = true;
    ws.params = &gp;
    ws.play_mode = PlayMode::PlayOn;
    ws.self.side = Side::Left;
    ws.self.pos_count = ws.ball.pos_count = ws.ball.vel_count = 0;
  }
};

/// A mid-game scene: ball rolling through midfield, 10 teammates and 11 opponents spread out.
void fill_match_scene(World& w) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-45.0, 45.0), y(-30.0, 30.0), a(-180.0, 180.0), v(0.0, 0.5);
  w.ws.self.pos = {-10, 5};
  w.ws.self.body = 30;
  w.ws.ball.pos = {0, 0};
  w.ws.ball.vel = {1.6, -0.9};
  w.ws.player_count = 21;
  for (int i = 0; i < w.ws.player_count; ++i) {
    PlayerInfo& p = w.ws.players[i];
    p.side = i < 10 ? Side::Left : Side::Right;
    p.unum = i < 10 ? i + 2 : i - 9;
    p.type_id = 0;
    p.pos = {x(rng), y(rng)};
    p.vel = Vec2::polar(v(rng), a(rng));
    p.body = a(rng);
    p.pos_count = i % 4;
    p.vel_count = p.body_count = i % 3;
  }
}

void BM_InterceptTableUpdate(benchmark::State& state) {
  World w;
  fill_match_scene(w);
  InterceptTable table;
  for (auto _ : state) {
    table.update(w.ws);
    benchmark::DoNotOptimize(table.our_steps());
  }
}
BENCHMARK(BM_InterceptTableUpdate);

void BM_SelfIntercept(benchmark::State& state) {
  World w;
  fill_match_scene(w);
  for (auto _ : state) benchmark::DoNotOptimize(predict_self_intercept(w.ws).steps);
}
BENCHMARK(BM_SelfIntercept);

void BM_SmartKickThreeKicks(benchmark::State& state) {
  World w;
  w.ws.self.pos = {0, 0};
  w.ws.self.body = 0;
  w.ws.ball.pos = {0.6, 0.0};
  w.ws.ball.vel = {0.3, 0.2};
  for (auto _ : state) benchmark::DoNotOptimize(plan_smart_kick(w.ws, Vec2{-30.0, 10.0}, 3.0).kicks);
}
BENCHMARK(BM_SmartKickThreeKicks);

void BM_SmartKickOneKick(benchmark::State& state) {
  World w;
  w.ws.self.pos = {0, 0};
  w.ws.ball.pos = {0.5, 0.0};
  for (auto _ : state) benchmark::DoNotOptimize(plan_smart_kick(w.ws, Vec2{30.0, 0.0}, 2.0).kicks);
}
BENCHMARK(BM_SmartKickOneKick);

}  // namespace
}  // namespace fullback::skills
