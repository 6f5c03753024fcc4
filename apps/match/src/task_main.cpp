// fullback-match-task: plays one match of a series on this node, as one task of a Slurm array
// job that fullback-match's slurm backend submitted: reads the series (OUT/slurm/series.toml),
// starts the server on free local ports and both teams, writes OUT/match_N/ like the local
// backend and the result to OUT/match_N/result.toml, for the runner to collect.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include <fullback/match/free_ports.h>
#include <fullback/match/match_runner.h>
#include <fullback/match/series_spec.h>

namespace {

constexpr std::string_view kUsage = R"(usage: fullback-match-task --spec FILE --index N

Plays match N of the series in FILE (written by fullback-match --backend slurm) on this machine
and writes its result next to its logs (OUT/match_N/result.toml). Exit status: 0 when a result
was written (a match that went wrong is a result too: an invalid one), 2 on bad options or spec,
1 when the result could not be written.
)";

}  // namespace

int main(int argc, char** argv) {
  std::string spec;
  long index = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage.data(), stdout);
      return 0;
    }
    if ((a == "--spec" || a == "--index") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--spec") {
        spec = v;
      } else {
        char* end = nullptr;
        index = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || index < 0) {
          std::fprintf(stderr, "fullback-match-task: --index: '%s' is not a match number\n", v.c_str());
          return 2;
        }
      }
      continue;
    }
    std::fprintf(stderr, "fullback-match-task: unknown option or missing value '%s' (see --help)\n", argv[i]);
    return 2;
  }
  if (spec.empty() || index < 0) {
    std::fprintf(stderr, "fullback-match-task: --spec and --index are required (see --help)\n");
    return 2;
  }
  fullback::match::RunnerConfig cfg;
  if (const std::string err = fullback::match::read_series_spec(spec, cfg); !err.empty()) {
    std::fprintf(stderr, "fullback-match-task: %s\n", err.c_str());
    return 2;
  }
  if (index >= cfg.matches) {
    std::fprintf(stderr, "fullback-match-task: match %ld is not in the series (%d matches)\n", index, cfg.matches);
    return 2;
  }
  const int i = static_cast<int>(index);
  // Tasks of one job share a node: start each one's search elsewhere.
  const char* job = std::getenv("SLURM_JOB_ID");
  const unsigned seed = static_cast<unsigned>(i) + (job ? static_cast<unsigned>(std::strtoul(job, nullptr, 10)) * 7u : 0u);
  fullback::match::MatchResult r;
  const int port = fullback::match::find_free_port_triple(cfg.base_port, seed);
  if (port < 0) {
    r.index = i;
    r.invalid_reason = "no three free UDP ports from " + std::to_string(cfg.base_port) + " on this node";
  } else {
    std::printf("fullback-match-task: match %d on ports %d..%d\n", i, port, port + 2);
    std::fflush(stdout);
    r = fullback::match::play_match(cfg, i, port);
  }
  const auto file = std::filesystem::path(cfg.out_dir) / ("match_" + std::to_string(i)) / "result.toml";
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (const std::string err = fullback::match::save_match_result(file.string(), r); !err.empty()) {
    std::fprintf(stderr, "fullback-match-task: %s\n", err.c_str());
    return 1;
  }
  std::printf("fullback-match-task: match %d %s %d-%d in %.1f s -> %s\n", i, r.valid ? "valid" : "invalid", r.goals_for,
              r.goals_against, r.wall_seconds, file.c_str());
  if (!r.valid) std::printf("fullback-match-task: invalid: %s\n", r.invalid_reason.c_str());
  return 0;
}
