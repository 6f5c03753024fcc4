#pragma once
// The report of an experiment: a Table 1-style Markdown table per arm (W/D/L, win rate, expected
// win rate W/(W+L), goals and shots for/against, each with its 95% interval, the paper's numbers
// beside ours when the file gives them), the differences from the baseline arm with their
// intervals and tests, and the speed confound (command latency, same-cycle kick contests); the
// same as JSON for the plots (tools/plot_experiment.py) and for other tools.
#include <iosfwd>
#include <vector>

#include <fullback/experiment/arm_statistics.h>
#include <fullback/experiment/experiment_config.h>

namespace fullback::experiment {

struct ExperimentReport {
  const ExperimentConfig* config = nullptr;
  std::string server;                 ///< the resolved server command
  std::vector<ArmSummary> arms;
  std::vector<ArmComparison> comparisons;  ///< every arm but the baseline, against it
};

ExperimentReport make_report(const ExperimentConfig& c, const std::string& server,
                             const std::vector<std::vector<MatchRecord>>& records);

void write_markdown(std::ostream& out, const ExperimentReport& r);
void write_json(std::ostream& out, const ExperimentReport& r);

}  // namespace fullback::experiment
