// fullback-analyse: how a match was played, from its game log (.rcg) -- possession, passes,
// interceptions, shots, offsides, stamina, and how each goal was made. One log: a match report;
// several: a series report seen from the team under test (--team NAME, else the left side).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/analysis/analysis_report.h>

namespace {

constexpr std::string_view kUsage = R"(usage: fullback-analyse [options] LOG.rcg [LOG.rcg ...]

Analyses game logs of fullback-sim or rcssserver (text ULG5/ULG6). One log: a match report;
several: a series report with the sums over all of them. Markdown goes to stdout unless --md.

options:
  --team NAME     the team under test, found by its name in each log (default: the left side)
  --md FILE       write the Markdown report to FILE
  --json FILE     write the JSON report to FILE
  -h, --help      this text
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> logs;
  std::string team, md_path, json_path;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fullback-analyse: %s needs a value\n", what);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help") { std::cout << kUsage; return 0; }
    else if (a == "--team") team = value("--team");
    else if (a == "--md") md_path = value("--md");
    else if (a == "--json") json_path = value("--json");
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "fullback-analyse: unknown option '%s' (see --help)\n", argv[i]);
      return 2;
    } else logs.emplace_back(a);
  }
  if (logs.empty()) {
    std::fprintf(stderr, "fullback-analyse: no game log given (see --help)\n");
    return 2;
  }
  std::vector<fullback::analysis::SeriesEntry> entries;
  int failed = 0;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    fullback::analysis::SeriesEntry e;
    e.index = static_cast<int>(i);
    e.analysis = fullback::analysis::analyse_rcg(logs[i]);
    if (!e.analysis.ok) {
      std::fprintf(stderr, "fullback-analyse: %s\n", e.analysis.error.c_str());
      ++failed;
    }
    e.under_test_on_right = !team.empty() && e.analysis.side[1].team == team;
    if (!team.empty() && e.analysis.ok && e.analysis.side[0].team != team && e.analysis.side[1].team != team)
      std::fprintf(stderr, "fullback-analyse: %s: no team named '%s' (taken as the left side)\n", logs[i].c_str(),
                   team.c_str());
    entries.push_back(std::move(e));
  }
  const std::string us = !team.empty() ? team : "left";
  const std::string them = team.empty() ? "right" : "opponent";
  auto markdown = [&](std::ostream& out) {
    if (entries.size() == 1)
      fullback::analysis::write_match_markdown(out, entries[0].analysis, entries[0].under_test_on_right ? 1 : 0);
    else fullback::analysis::write_series_markdown(out, entries, us, them);
  };
  if (md_path.empty()) markdown(std::cout);
  else {
    std::ofstream md(md_path);
    if (!md) { std::fprintf(stderr, "fullback-analyse: cannot write %s\n", md_path.c_str()); return 1; }
    markdown(md);
  }
  if (!json_path.empty()) {
    std::ofstream json(json_path);
    if (!json) { std::fprintf(stderr, "fullback-analyse: cannot write %s\n", json_path.c_str()); return 1; }
    if (entries.size() == 1) fullback::analysis::write_match_json(json, entries[0].analysis);
    else fullback::analysis::write_series_json(json, entries);
  }
  return failed == static_cast<int>(entries.size()) ? 1 : 0;
}
