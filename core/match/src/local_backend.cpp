#include <fullback/match/series_backend.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include <fullback/match/slurm_backend.h>

namespace fullback::match {

std::vector<MatchResult> LocalBackend::run(const RunnerConfig& cfg, const ProgressFn& progress) {
  std::vector<MatchResult> results;
  std::mutex mu;
  std::atomic<int> next{0};
  const int jobs = std::max(1, std::min(cfg.jobs, cfg.matches));
  std::vector<std::thread> workers;
  for (int slot = 0; slot < jobs; ++slot) {
    workers.emplace_back([&, slot] {
      for (int i = next++; i < cfg.matches; i = next++) {
        MatchResult r = play_match(cfg, i, cfg.base_port + 10 * slot);
        std::lock_guard lock(mu);
        results.push_back(std::move(r));
        if (progress) progress(results, cfg.matches);
      }
    });
  }
  for (auto& w : workers) w.join();
  std::sort(results.begin(), results.end(), [](const MatchResult& a, const MatchResult& b) { return a.index < b.index; });
  return results;
}

std::unique_ptr<SeriesBackend> make_backend(const BackendOptions& options) {
  if (options.kind == BackendKind::Slurm) return std::make_unique<SlurmBackend>(options.slurm);
  return std::make_unique<LocalBackend>();
}

}  // namespace fullback::match
