#include "decision_maker_factory.h"

#include <filesystem>
#include <iostream>

#include <fullback/dataset/dataset_writer.h>
#include <fullback/plugin_host/team_decision_maker.h>

namespace fullback::player {

namespace {

// The dataset writer the team file's [dataset] and the --dataset-* options ask for, or nullptr.
std::unique_ptr<dataset::DatasetWriter> make_dataset_writer(const agent::PlayerOptions& o, const host::TeamConfig& cfg) {
  const host::DatasetConfig& d = cfg.dataset;
  const bool on = !o.dataset_dir.empty() || d.enabled;
  if (!on) return nullptr;
  dataset::WriterOptions w;
  w.dir = o.dataset_dir.empty() ? d.dir : std::filesystem::path(o.dataset_dir);
  if (w.dir.empty())
    throw host::ConfigError(d.pos.str() + ": [dataset] is enabled but names no dir (dir = \"...\" or fullback-player --dataset-dir)");
  w.truth = o.dataset_truth || d.truth;
  w.flush_rows = d.flush_rows;
  w.match = o.dataset_match >= 0 ? o.dataset_match : d.match;
  w.team = o.team;
  for (const auto& p : cfg.players) {
    const host::RoleConfig& r = cfg.role_of(p.unum);
    std::string s;
    for (host::Slot slot : {host::Slot::Move, host::Slot::Kick, host::Slot::View}) {
      const auto& sc = r.slot(slot);
      const bool full = sc && sc->world == WorldSource::Fullstate;
      // Appends, not "literal" + std::string: GCC 12's -Wrestrict misfires on the latter.
      if (!s.empty()) s.append(" ");
      s.append(host::slot_name(slot)).append("=").append(full ? "fullstate" : "noisy");
    }
    w.slot_worlds[p.unum] = s;
  }
  return std::make_unique<dataset::DatasetWriter>(std::move(w), &std::cerr);
}

}  // namespace

std::string default_team_file() {
  for (const char* candidate : {FULLBACK_SOURCE_TEAM_FILE, FULLBACK_INSTALLED_TEAM_FILE}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return {};
}

std::unique_ptr<agent::DecisionMaker> make_decision_maker(const agent::PlayerOptions& options, std::string& error) {
  std::string file = options.team_config;
  if (file.empty()) {
    file = default_team_file();
    if (file.empty()) {
      error = std::string("no --team-config given and no default team file (looked for ") + FULLBACK_SOURCE_TEAM_FILE +
              " and " + FULLBACK_INSTALLED_TEAM_FILE + ")";
      return nullptr;
    }
  }
  // The role is chosen at the first cycle from the number the server assigned; every role's
  // plugins are loaded and checked here, before connecting.
  try {
    auto dm = std::make_unique<host::TeamDecisionMaker>(file, &std::cerr);
    if (auto writer = make_dataset_writer(options, dm->config())) dm->set_kick_observer(std::move(writer));
    return dm;
  } catch (const std::exception& e) {
    error = e.what();
    return nullptr;
  }
}

}  // namespace fullback::player
