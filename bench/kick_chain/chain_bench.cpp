// Decision time of the chain kick plugin per kickable cycle over varied, plausible 11 v 11
// scenes (fixed seed): p50 / p99 of the decision, nodes per decision and nodes per millisecond.
//   kick_chain_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <random>
#include <vector>

#include <time.h>

#include <fullback/kick_chain/chain_search.h>
#include <fullback/sdk/plugin.h>
#include <fullback/testkit/run_decision.h>
#include <fullback/testkit/scenario.h>

FULLBACK_DECLARE_PLUGIN(kick, chain);

namespace {

using namespace fullback;
using testkit::Scenario;

// A 4-4-2 home shape (own-team frame) shifted towards the ball, with per-player noise.
constexpr Vec2 kHome[11] = {{-50, 0}, {-36, -20}, {-38, -7}, {-38, 7}, {-36, 20}, {-15, -22},
                            {-17, -7}, {-17, 7}, {-15, 22}, {-2, -6}, {-2, 6}};

std::vector<Scenario> make_scenes(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> bx(-40, 45), by(-30, 30), noise(-4, 4), body(-180, 180);
  std::uniform_int_distribution<int> holder_pick(1, 10);
  std::vector<Scenario> out;
  for (int k = 0; k < count; ++k) {
    const Vec2 ball{bx(rng), by(rng)};
    const auto shape = [&](Vec2 home, bool ours) {
      // Team shifts with the ball: 0.6 in x, 0.4 in y; opponents mirrored (they attack -x).
      const Vec2 h = ours ? home : Vec2{-home.x, -home.y};
      Vec2 p{h.x * 0.75 + ball.x * 0.55 + noise(rng), h.y * 0.8 + ball.y * 0.35 + noise(rng)};
      p.x = std::clamp(p.x, -51.0, 51.0);
      p.y = std::clamp(p.y, -32.0, 32.0);
      return p;
    };
    const int holder = holder_pick(rng);  // index of the ball holder in kHome (never the goalie)
    Scenario s;
    s.self(holder + 1, ball - Vec2{0.6, 0.0}, 0.0);
    s.ball(ball);
    for (int i = 0; i < 11; ++i)
      if (i != holder) s.teammate(i + 1, i == 0 ? Vec2{-50 + ball.x * 0.1, ball.y * 0.1} : shape(kHome[i], true));
    for (int i = 0; i < 11; ++i) {
      Vec2 p = i == 0 ? Vec2{50 - std::max(0.0, ball.x - 30) * 0.1, ball.y * 0.1} : shape(kHome[i], false);
      if (i == 1) p = ball + Vec2{2.0 + noise(rng) * 0.5, noise(rng) * 0.5};  // one presser near the ball
      s.opponent(i + 1, p, i == 0);
    }
    out.push_back(s);
  }
  return out;
}

// CPU time of this thread: the machine is shared, so wall-clock percentiles include waiting
// for a core; both are reported.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, q * (v.size() - 1) + 0.5))];
}

// One decide() per iteration, cycling through 500 scenes; percentiles over all iterations.
void BM_ChainDecide(benchmark::State& state) {
  const auto scenes = make_scenes(500, 20261213);
  const testkit::TestContext ctx;
  const std::string toml = "max_nodes = " + std::to_string(state.range(0)) + "\nmax_depth = " + std::to_string(state.range(1)) + "\ntime_budget_ms = " + std::to_string(state.range(2));
  auto plugin = testkit::create_plugin(fullback_plugin_descriptor_kick_chain(),
                                       testkit::params_for(fullback_plugin_descriptor_kick_chain(), toml), ctx);
  auto* kick = dynamic_cast<KickBehaviour*>(plugin.get());
  std::vector<double> ms, cpu;
  ms.reserve(200000);
  cpu.reserve(200000);
  std::size_t i = 0;
  for (auto _ : state) {
    const Scenario& s = scenes[i++ % scenes.size()];
    const WorldView view = s.view();
    CommandSet cmds;
    Actions act(cmds, view);
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    KickDecision d = kick->decide(view, act);
    const auto t1 = std::chrono::steady_clock::now();
    cpu.push_back(thread_cpu_ms() - c0);
    benchmark::DoNotOptimize(d);
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  state.counters["cpu_p50_ms"] = percentile(cpu, 0.50);
  state.counters["cpu_p99_ms"] = percentile(cpu, 0.99);
  state.counters["wall_p50_ms"] = percentile(ms, 0.50);
  state.counters["wall_p99_ms"] = percentile(ms, 0.99);
}
// Args: max_nodes, max_depth, time_budget_ms (5: the default; 80: only the node budget binds).
BENCHMARK(BM_ChainDecide)->Args({500, 3, 5})->Args({500, 3, 80})->Args({500, 2, 80})->Args({500, 4, 80})->Unit(benchmark::kMicrosecond);

// The search alone, with its own statistics: nodes per decision and per millisecond.
void BM_ChainSearch(benchmark::State& state) {
  const auto scenes = make_scenes(500, 20261213);
  kick_chain::ChainConfig cfg = kick_chain::ChainConfig::from_params(testkit::params_for(
      fullback_plugin_descriptor_kick_chain(),
      "max_nodes = " + std::to_string(state.range(0)) + "\nmax_depth = " + std::to_string(state.range(1)) + "\ntime_budget_ms = " + std::to_string(state.range(2))));
  kick_chain::ChainPlanner planner(cfg);
  std::vector<double> nodes, ms, cpu;
  nodes.reserve(200000);
  ms.reserve(200000);
  cpu.reserve(200000);
  double total_nodes = 0, total_ms = 0, total_cpu = 0;
  int time_hits = 0, deep = 0;
  std::array<int, 8> kinds{};  // first action kind + 1 (0: root best, i.e. hold)
  std::size_t i = 0;
  for (auto _ : state) {
    const Scenario& s = scenes[i++ % scenes.size()];
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    planner.plan(s.view());
    const auto t1 = std::chrono::steady_clock::now();
    const double c = thread_cpu_ms() - c0;
    cpu.push_back(c);
    total_cpu += c;
    const auto& st = planner.search().stats();
    const double t = std::chrono::duration<double, std::milli>(t1 - t0).count();
    nodes.push_back(st.nodes_evaluated);
    ms.push_back(t);
    total_nodes += st.nodes_evaluated;
    total_ms += t;
    time_hits += st.time_limit_hit ? 1 : 0;
    deep += planner.search().node(planner.search().best()).depth >= 2 ? 1 : 0;
    const auto* first = planner.search().first_action();
    ++kinds[first ? static_cast<std::size_t>(first->kind) + 1 : 0];
  }
  state.counters["cpu_p50_ms"] = percentile(cpu, 0.50);
  state.counters["cpu_p99_ms"] = percentile(cpu, 0.99);
  state.counters["wall_p50_ms"] = percentile(ms, 0.50);
  state.counters["wall_p99_ms"] = percentile(ms, 0.99);
  state.counters["nodes_p50"] = percentile(nodes, 0.50);
  state.counters["nodes_p99"] = percentile(nodes, 0.99);
  state.counters["nodes_max"] = percentile(nodes, 1.0);
  state.counters["nodes_per_cpu_ms"] = total_nodes / std::max(total_cpu, 1e-9);
  state.counters["nodes_per_wall_ms"] = total_nodes / std::max(total_ms, 1e-9);
  state.counters["time_limit_share"] = static_cast<double>(time_hits) / static_cast<double>(ms.size());
  const double n = static_cast<double>(ms.size());
  state.counters["share_hold"] = (kinds[0] + kinds[1 + static_cast<int>(kick_chain::ActionKind::Hold)]) / n;
  state.counters["share_dribble"] = kinds[1 + static_cast<int>(kick_chain::ActionKind::Dribble)] / n;
  state.counters["share_pass"] = (kinds[1 + static_cast<int>(kick_chain::ActionKind::DirectPass)] +
                                  kinds[1 + static_cast<int>(kick_chain::ActionKind::LeadPass)] +
                                  kinds[1 + static_cast<int>(kick_chain::ActionKind::ThroughPass)] +
                                  kinds[1 + static_cast<int>(kick_chain::ActionKind::Cross)]) / n;
  state.counters["share_shoot"] = kinds[1 + static_cast<int>(kick_chain::ActionKind::Shoot)] / n;
  state.counters["best_depth_ge2_share"] = static_cast<double>(deep) / static_cast<double>(ms.size());
}
BENCHMARK(BM_ChainSearch)->Args({500, 3, 5})->Args({500, 3, 80})->Args({500, 2, 80})->Args({500, 4, 80})->Unit(benchmark::kMicrosecond);

}  // namespace
