#include <fullback/experiment/experiment_runner.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace fullback::experiment {
namespace {

namespace fs = std::filesystem;

std::string team(const char* name, double p50) {
  std::string s = "echo 'fullback-player ";
  s += name;
  s += " 1: cycles=10 missed=0 late=0 lost_commands=0 errors=0 parse_failures=0 latency_p50_ms=";
  s += std::to_string(p50);
  s += " latency_p99_ms=9'; sleep 30";
  return s;
}

ExperimentConfig config(const fs::path& out) {
  ExperimentConfig c;
  c.name = "t";
  c.server = FAKE_SERVER;  // prints "Score: 2 - 1": the left team wins
  c.matches = 2;
  c.jobs = 2;
  c.base_port = 29300;
  c.half_time_seconds = 5;
  c.timeout_seconds = 20;
  c.out_dir = out.string();
  c.opponent = {"opp", "Opp", team("Opp", 0.7), false, {}, {}};
  c.arms.push_back({"arm one", "Arm", team("Arm", 0.3), true, {"server::x=1"}, {}});
  c.baseline = "arm one";
  return c;
}

TEST(ExperimentRunner, SetupAlternatesSidesAndGivesFullstateToTheArmsSide) {
  const ExperimentConfig c = config("/tmp/unused");
  const auto plan = plan_matches(c);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_FALSE(plan[0].arm_on_right);
  EXPECT_TRUE(plan[1].arm_on_right);
  EXPECT_EQ(plan[1].dir, fs::path("/tmp/unused/arm_one/match_1"));
  const MatchSetup left = setup_for(c, plan[0]);
  EXPECT_EQ(left.left_name, "Arm");
  EXPECT_EQ(left.server_args, (std::vector<std::string>{"server::x=1", "server::fullstate_l=true"}));
  const MatchSetup right = setup_for(c, plan[1]);
  EXPECT_EQ(right.left_name, "Opp");
  EXPECT_EQ(right.right_cmd, c.arms[0].command);
  EXPECT_EQ(right.server_args, (std::vector<std::string>{"server::x=1", "server::fullstate_r=true"}));
}

TEST(ExperimentRunner, PlaysFromTheArmsViewAndAReRunPlaysOnlyTheMissingMatches) {
  const fs::path out = fs::temp_directory_path() / "fullback_experiment_runner_test";
  fs::remove_all(out);
  ExperimentConfig c = config(out);
  const RunOptions o{"/nonexistent-build", false, {}};
  RunProgress last;
  auto records = run_experiment(c, o, [&](const RunProgress& p) { last = p; });
  EXPECT_EQ(last.to_play, 2);
  EXPECT_EQ(last.played, 2);
  ASSERT_EQ(records.size(), 1u);
  ASSERT_EQ(records[0].size(), 2u);
  const MatchRecord& m0 = records[0][0];
  const MatchRecord& m1 = records[0][1];
  ASSERT_TRUE(m0.result.valid) << m0.result.invalid_reason;
  ASSERT_TRUE(m1.result.valid) << m1.result.invalid_reason;
  EXPECT_EQ(m0.result.goals_for, 2) << "arm on the left wins 2 - 1";
  EXPECT_FALSE(m0.result.under_test_on_right);
  EXPECT_EQ(m1.result.goals_for, 1) << "arm on the right loses 1 - 2";
  EXPECT_EQ(m1.result.goals_against, 2);
  EXPECT_TRUE(m1.result.under_test_on_right);
  EXPECT_NEAR(m1.arm_latency.p50_ms, 0.3, 1e-9) << "the arm's console, not the opponent's";
  EXPECT_NEAR(m1.opponent_latency.p50_ms, 0.7, 1e-9);
  EXPECT_FALSE(m1.contests_read) << "the fake server writes no game log";
  EXPECT_TRUE(fs::exists(out / "arm_one" / "match_1" / "result.txt"));

  c.matches = 3;
  records = run_experiment(c, o, [&](const RunProgress& p) { last = p; });
  EXPECT_EQ(last.reused, 2);
  EXPECT_EQ(last.to_play, 1);
  ASSERT_EQ(records[0].size(), 3u);
  EXPECT_EQ(records[0][2].result.index, 2);
  EXPECT_EQ(stored_records(c, o)[0].size(), 3u);

  c.half_time_seconds = 6;  // other options: the stored results do not count
  EXPECT_EQ(stored_records(c, o)[0].size(), 0u);
  c.half_time_seconds = 5;
  c.opponent.team_name = "Other";  // another opponent neither
  EXPECT_EQ(stored_records(c, o)[0].size(), 0u);
  fs::remove_all(out);
}

TEST(ExperimentRunner, OnSlurmEveryMissingMatchGoesToTheClusterAtOnceWithTheSameRecords) {
  const fs::path out = fs::temp_directory_path() / "fullback_experiment_runner_slurm_test";
  fs::remove_all(out);
  fs::create_directories(out / "fake-slurm");
  ::setenv("FAKE_SLURM_DIR", (out / "fake-slurm").c_str(), 1);  // tests/match/fake_sbatch.sh
  ExperimentConfig c = config(out / "exp");
  RunOptions o{"/nonexistent-build", false, {}};
  o.backend.kind = match::BackendKind::Slurm;
  o.backend.slurm.sbatch = FAKE_SBATCH;
  o.backend.slurm.squeue = FAKE_SQUEUE;
  o.backend.slurm.scancel = FAKE_SCANCEL;
  o.backend.slurm.task_binary = FULLBACK_MATCH_TASK;
  o.backend.slurm.poll_seconds = 0.2;
  RunProgress last;
  int calls = 0;
  const auto records = run_experiment(c, o, [&](const RunProgress& p) {
    last = p;
    ++calls;
  });
  ::unsetenv("FAKE_SLURM_DIR");
  EXPECT_EQ(calls, 3);  // the start, then each match
  EXPECT_EQ(last.played, 2);
  ASSERT_EQ(records.size(), 1u);
  ASSERT_EQ(records[0].size(), 2u);
  const MatchRecord& m0 = records[0][0];
  const MatchRecord& m1 = records[0][1];
  ASSERT_TRUE(m0.result.valid) << m0.result.invalid_reason;
  ASSERT_TRUE(m1.result.valid) << m1.result.invalid_reason;
  EXPECT_EQ(m0.result.goals_for, 2);
  EXPECT_EQ(m1.result.goals_for, 1);
  EXPECT_TRUE(m1.result.under_test_on_right);
  EXPECT_EQ(m1.result.index, 1);
  EXPECT_NEAR(m1.arm_latency.p50_ms, 0.3, 1e-9);
  EXPECT_TRUE(fs::exists(out / "exp" / "arm_one" / "match_1" / "result.txt"));
  EXPECT_TRUE(fs::exists(out / "exp" / "arm_one" / "match_1" / "match_0" / "result.toml"));
  // One array with both matches.
  EXPECT_TRUE(fs::exists(out / "exp" / "slurm" / "submission_0.list"));
  EXPECT_FALSE(fs::exists(out / "exp" / "slurm" / "submission_1.list"));
  // A re-run reads the stored records and submits nothing.
  const auto again = run_experiment(c, o, [&](const RunProgress& p) { last = p; });
  EXPECT_EQ(last.reused, 2);
  EXPECT_EQ(last.to_play, 0);
  EXPECT_FALSE(fs::exists(out / "exp" / "slurm" / "submission_1.list"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace fullback::experiment
