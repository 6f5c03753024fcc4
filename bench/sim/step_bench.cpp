// CPU time of one simulation step with 22 players sending typical commands (dash / turn / kick /
// turn_neck), noise on, referees on. Target: well under 1/3 of rcssserver's 2.4 ms per step
// (which includes its sensors; the sensors are built by the server layer, not measured here).
#include <benchmark/benchmark.h>

#include "scripted_match.h"

namespace {

using fullback::sim::Simulator;
namespace t = fullback::sim::test;

// Commands + step, as the server does per cycle.
void BM_CommandsAndStep(benchmark::State& state) {
  Simulator sim = t::make_scripted_match(3, true, 0);
  for (auto _ : state) {
    t::keep_playing(sim);
    t::command_scripted_players(sim);
    sim.step();
    sim.clear_messages();
    benchmark::DoNotOptimize(sim.state().ball.pos);
  }
  state.counters["time"] = sim.state().time;
  state.counters["goals"] = sim.state().score[0] + sim.state().score[1];
}
BENCHMARK(BM_CommandsAndStep);

// A more typical picture: one chaser per team, the others keep their shape.
void BM_CommandsAndStepSpread(benchmark::State& state) {
  Simulator sim = t::make_scripted_match(3, true, 0);
  for (auto _ : state) {
    t::keep_playing(sim);
    t::command_scripted_players(sim, false);
    sim.step();
    sim.clear_messages();
    benchmark::DoNotOptimize(sim.state().ball.pos);
  }
  state.counters["goals"] = sim.state().score[0] + sim.state().score[1];
}
BENCHMARK(BM_CommandsAndStepSpread);

// The step alone, with the same commands re-issued on a pre-made copy outside the timing.
void BM_StepOnly(benchmark::State& state) {
  Simulator sim = t::make_scripted_match(3, true, 0);
  for (auto _ : state) {
    state.PauseTiming();
    t::keep_playing(sim);
    t::command_scripted_players(sim);
    state.ResumeTiming();
    sim.step();
    sim.clear_messages();
    benchmark::DoNotOptimize(sim.state().ball.pos);
  }
}
BENCHMARK(BM_StepOnly);

// Forking the match (what a plugin test does before asking "what if").
void BM_CopySimulator(benchmark::State& state) {
  Simulator sim = t::make_scripted_match(3, true, 0);
  for (auto _ : state) {
    Simulator copy = sim;
    benchmark::DoNotOptimize(copy.state().ball.pos);
  }
}
BENCHMARK(BM_CopySimulator);

}  // namespace

BENCHMARK_MAIN();
