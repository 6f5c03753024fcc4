// World-model update time per cycle on recorded messages (decoded beforehand):
// sense_body + see (when one arrived) + hear + prepare_decision.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include <fullback/wm_accuracy/transcript.h>
#include <fullback/world/fullstate_world_model.h>
#include <fullback/world/world_model.h>

namespace {

using namespace fullback;

// Loaded by each benchmark before its timed loop (FULLBACK_WM_BENCH_TRANSCRIPT overrides).
std::unique_ptr<wm_accuracy::Transcript> load_transcript() {
  std::string error;
  const char* env = std::getenv("FULLBACK_WM_BENCH_TRANSCRIPT");
  auto r = wm_accuracy::load_transcript(env ? env : FULLBACK_WORLD_TEST_DATA "/synch_fullstate_l10_t0-399.txt", error);
  if (!r) std::fprintf(stderr, "world_bench: %s\n", error.c_str());
  return r;
}

// Whole cycles, in order (the model needs continuity): one iteration = one cycle.
void BM_WorldModelCycle(benchmark::State& state) {
  const auto owned = load_transcript();
  const auto* t = owned.get();
  if (!t || t->cycles.empty()) {
    state.SkipWithError("no transcript");
    return;
  }
  auto wm = std::make_unique<world::WorldModel>(t->params);
  wm->set_identity(t->side, t->unum, t->goalie, t->team_name);
  std::size_t i = 0;
  std::int64_t sees = 0;
  for (auto _ : state) {
    if (i == t->cycles.size()) {
      state.PauseTiming();
      wm = std::make_unique<world::WorldModel>(t->params);
      wm->set_identity(t->side, t->unum, t->goalie, t->team_name);
      i = 0;
      state.ResumeTiming();
    }
    const auto& c = t->cycles[i++];
    for (const auto& m : c.type_changes) wm->update_change_player_type(m);
    wm->update_sense_body(c.sense_body, c.last_sent);
    if (c.has_see) {
      wm->update_see(c.see);
      ++sees;
    }
    for (const auto& h : c.hears) wm->update_hear(h);
    wm->prepare_decision();
    benchmark::DoNotOptimize(wm->state().self.pos);
  }
  state.counters["see_share"] = benchmark::Counter(static_cast<double>(sees) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_WorldModelCycle);

// Only cycles with a see, to show the cost of localisation + matching.
void BM_WorldModelSeeCycle(benchmark::State& state) {
  const auto owned = load_transcript();
  const auto* t = owned.get();
  if (!t || t->cycles.empty()) {
    state.SkipWithError("no transcript");
    return;
  }
  world::WorldModel wm(t->params);
  wm.set_identity(t->side, t->unum, t->goalie, t->team_name);
  // Warm up through the whole transcript once, then replay the see cycles repeatedly.
  for (const auto& c : t->cycles) {
    wm.update_sense_body(c.sense_body, c.last_sent);
    if (c.has_see) wm.update_see(c.see);
    wm.prepare_decision();
  }
  std::size_t i = 0;
  for (auto _ : state) {
    while (!t->cycles[i].has_see) i = (i + 1) % t->cycles.size();
    const auto& c = t->cycles[i];
    i = (i + 1) % t->cycles.size();
    wm.update_sense_body(c.sense_body, c.last_sent);
    wm.update_see(c.see);
    wm.prepare_decision();
    benchmark::DoNotOptimize(wm.state().self.pos);
  }
}
BENCHMARK(BM_WorldModelSeeCycle);

void BM_FullstateWorldModel(benchmark::State& state) {
  const auto owned = load_transcript();
  const auto* t = owned.get();
  if (!t || t->cycles.empty()) {
    state.SkipWithError("no transcript");
    return;
  }
  world::FullstateWorldModel fwm(t->params);
  fwm.set_identity(t->side, t->unum, t->goalie, t->team_name);
  std::size_t i = 0;
  for (auto _ : state) {
    while (!t->cycles[i].has_fullstate) i = (i + 1) % t->cycles.size();
    fwm.update_fullstate(t->cycles[i].fullstate);
    fwm.prepare_decision();
    i = (i + 1) % t->cycles.size();
    benchmark::DoNotOptimize(fwm.state().self.pos);
  }
}
BENCHMARK(BM_FullstateWorldModel);

}  // namespace

BENCHMARK_MAIN();
