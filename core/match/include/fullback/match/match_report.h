#pragma once
// Writers for a match series: console table, JSON and Markdown.
#include <iosfwd>
#include <string>
#include <vector>

#include <fullback/match/match_stats.h>

namespace fullback::match {

struct SeriesInfo {
  std::string left_name;       ///< team under test
  std::string right_name;      ///< opponent
  std::string server;          ///< "fullback-sim" or "rcssserver" (path)
  int half_time_seconds = 300;
  double shot_margin_m = 1.0;  ///< ShotOptions::goal_margin the shots were counted with
};

void write_console_table(std::ostream& out, const SeriesInfo& info, const MatchSummary& s);
void write_json(std::ostream& out, const SeriesInfo& info, const MatchSummary& s,
                const std::vector<MatchResult>& results);
void write_markdown(std::ostream& out, const SeriesInfo& info, const MatchSummary& s);

}  // namespace fullback::match
