// A short fullstate match on fullback-sim with the dataset on (config/teams/dataset.toml, the kick
// slot on the FWM): one row per kick decision of the kick plugin, labels equal to what the
// chain decided (its FULLBACK_CHAIN_TRACE line of the same player and cycle), no NaN where a
// mask says known, and the truth rows beside.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include <fullback/dataset/dataset_reader.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/sdk/kick_decision.h>

#include "match_harness.h"

namespace fullback::integration {
namespace {

namespace fs = std::filesystem;
using namespace fullback::features;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The dataset team file with the dataset on, writing into `dir` (role files found where the
// shipped team file finds them).
fs::path team_file_writing_to(const fs::path& work, const fs::path& dir) {
  std::string text = slurp(fs::path(FULLBACK_TEAMS_DIR) / "dataset.toml");
  const std::string config = fs::path(FULLBACK_TEAMS_DIR).parent_path().string();
  for (std::size_t at = 0; (at = text.find("\"../", at)) != std::string::npos;) text.replace(at, 4, "\"" + config + "/");
  const auto ds = text.find("[dataset]");
  EXPECT_NE(ds, std::string::npos);
  text = text.substr(0, ds) + "[dataset]\nenabled = true\ntruth = true\nflush_rows = 8\nmatch = 42\ndir = \"" + dir.string() + "\"\n";
  fs::create_directories(work);
  const fs::path file = work / "dataset_on.toml";
  std::ofstream(file) << text;
  return file;
}

struct Trace {
  int category = -1;
  std::string desc;
  double tx = 0, ty = 0, speed = 0;
};

// "CHAIN t=%d u=%d ball=.. cat=%d desc=%s tgt=%.1f,%.1f spd=%.2f ..." -> (unum, cycle) -> trace.
// A player may decide twice in a cycle (stoppage steps): the last decision of the cycle is kept
// on both sides, so only cycles with one decision are compared.
std::map<std::pair<int, int>, std::vector<Trace>> read_traces(const std::string& console) {
  std::map<std::pair<int, int>, std::vector<Trace>> out;
  std::istringstream in(console);
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find("CHAIN t=");
    if (at == std::string::npos) continue;
    int t = 0, u = 0, cat = 0;
    double bx, by, tx, ty, spd;
    char desc[32] = "";
    // desc may hold a space ("lead pass"): read up to " tgt=".
    if (std::sscanf(line.c_str() + at, "CHAIN t=%d u=%d ball=%lf,%lf cat=%d", &t, &u, &bx, &by, &cat) != 5) continue;
    const auto d0 = line.find("desc=", at), d1 = line.find(" tgt=", at);
    if (d0 == std::string::npos || d1 == std::string::npos) continue;
    std::snprintf(desc, sizeof desc, "%s", line.substr(d0 + 5, d1 - d0 - 5).c_str());
    if (std::sscanf(line.c_str() + d1, " tgt=%lf,%lf spd=%lf", &tx, &ty, &spd) != 3) continue;
    out[{u, t}].push_back(Trace{cat, desc, tx, ty, spd});
  }
  return out;
}

TEST(DatasetMatch, OneRowPerKickDecisionWithTheChainsLabels) {
  const fs::path work = fs::path(FULLBACK_INTEGRATION_RUNS_DIR) / "DatasetMatch";
  fs::remove_all(work);
  const fs::path dir = work / "ds";
  const fs::path team = team_file_writing_to(work / "config", dir);
  ::setenv("FULLBACK_CHAIN_TRACE", "1", 1);
  MatchSpec spec{{"Data", team}, {"Bare", {}}, 10, {"server::fullstate_l=true"}, work / "match"};
  const MatchRun run = play_match({FULLBACK_SIM, FULLBACK_TEAM, FULLBACK_PLAYER, FULLBACK_PLUGIN_DIR}, spec);
  ::unsetenv("FULLBACK_CHAIN_TRACE");
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  SCOPED_TRACE("logs in " + run.dir.string());

  // Kick decisions the plugin made (the host's fallbacks write no row), per player.
  long decisions = 0;
  for (const auto& s : run.left.slots) {
    if (s.slot != "kick") continue;
    EXPECT_EQ(s.fwm_missing, 0) << "the server sends fullstate";
    decisions += s.calls - s.exceptions - s.overruns;
  }
  ASSERT_GT(decisions, 0) << "nobody on the dataset team kicked";

  const dataset::DatasetDir d(dir);
  EXPECT_EQ(d.rows(), decisions) << "one row per kick decision";
  for (const auto& f : d.files()) {
    EXPECT_EQ(f.torn_bytes, 0) << f.path;
    EXPECT_EQ(f.header_rows, f.rows) << "the players left normally: every row flushed and counted";
    EXPECT_FALSE(f.truth.empty()) << "truth = true";
    EXPECT_EQ(f.opponent, "Bare");
  }

  const auto traces = read_traces(slurp(run.dir / "team_l.log"));
  const auto& cols = dataset_schema().columns();
  long compared = 0, nan_bad = 0;
  d.for_each_row([&](const dataset::DatasetFile&, std::span<const float> r) {
    EXPECT_EQ(r[kMetaMatch], 42.0f);
    EXPECT_EQ(r[kMetaKickWorld], 1.0f) << "the kick slot decided on the FWM";
    EXPECT_EQ(r[kMetaSide], 1.0f);
    for (int c = 0; c < kRowWidth; ++c) {
      if (!std::isnan(r[static_cast<std::size_t>(c)])) continue;
      const Column& col = cols[static_cast<std::size_t>(c)];
      if (col.section != Section::Feature || col.mask < 0 || r[static_cast<std::size_t>(col.mask)] > 0.5f) ++nan_bad;
    }
    const auto it = traces.find({static_cast<int>(r[kMetaUnum]), static_cast<int>(r[kMetaCycle])});
    if (it == traces.end()) {
      ADD_FAILURE() << "no chain trace for player " << r[kMetaUnum] << " cycle " << r[kMetaCycle];
      return;
    }
    if (it->second.size() != 1) return;
    const Trace& t = it->second[0];
    const auto desc = static_cast<KickDescription>(static_cast<int>(r[kRowLabelBegin + kLabelDescription]));
    EXPECT_EQ(static_cast<int>(r[kRowLabelBegin + kLabelCategory]), t.category);
    EXPECT_EQ(kick_description_name(desc), t.desc);
    EXPECT_NEAR(r[kRowLabelBegin + kLabelTargetX], t.tx, 0.051);
    EXPECT_NEAR(r[kRowLabelBegin + kLabelTargetY], t.ty, 0.051);
    EXPECT_NEAR(r[kRowLabelBegin + kLabelFirstKickSpeed], t.speed, 0.0051);
    if (desc == KickDescription::Hold || desc == KickDescription::Dribble) {
      EXPECT_EQ(r[kRowLabelBegin + kLabelTargetUnum], r[kMetaUnum]);
    }
    ++compared;
  });
  EXPECT_EQ(nan_bad, 0) << "NaN only where a mask says missing, never in meta or labels";
  EXPECT_GT(compared, decisions / 2) << "most rows compared with a trace";
  std::printf("dataset match: %ld kick decisions, %lld rows, %ld compared with the chain's trace\n", decisions,
              static_cast<long long>(d.rows()), compared);
}

}  // namespace
}  // namespace fullback::integration
