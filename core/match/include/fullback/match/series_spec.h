#pragma once
// The files a Slurm task and the runner exchange through the shared output folder: the series
// configuration every task plays its match with (OUT/slurm/series.toml) and each match's
// result (OUT/match_N/result.toml). Both are TOML written and read here only.
#include <iosfwd>
#include <string>

#include <fullback/match/match_runner.h>

namespace fullback::match {

/// Everything of cfg that playing one match needs (not the backend: a task plays here).
void write_series_spec(std::ostream& out, const RunnerConfig& cfg);
/// Reads a spec written by write_series_spec; returns an error naming the file and key, or "".
std::string read_series_spec(const std::string& path, RunnerConfig& out);

void write_match_result(std::ostream& out, const MatchResult& r);
/// Reads a result written by write_match_result; returns an error naming the file and key, or "".
std::string read_match_result(const std::string& path, MatchResult& out);

/// Writes r to path through a temporary file and a rename, so that the runner, which looks
/// for the file while tasks run, never reads half of it. Returns an error, or "".
std::string save_match_result(const std::string& path, const MatchResult& r);

}  // namespace fullback::match
