#include <fullback/sdk/behaviours.h>

#include <algorithm>
#include <cstdio>

namespace fullback {

// Out-of-line destructors give each interface one vtable and type_info, in the SDK library.
Plugin::~Plugin() = default;
MoveBehaviour::~MoveBehaviour() = default;
KickBehaviour::~KickBehaviour() = default;
ViewBehaviour::~ViewBehaviour() = default;
PluginContext::~PluginContext() = default;

std::string_view plugin_kind_name(PluginKind k) {
  switch (k) {
    case PluginKind::Move: return "move";
    case PluginKind::Kick: return "kick";
    case PluginKind::View: return "view";
    case PluginKind::Predictor: return "predictor";
  }
  return "unknown";
}

std::string_view kick_category_name(KickDecision::Category c) {
  switch (c) {
    case KickDecision::Category::None: return "none";
    case KickDecision::Category::Hold: return "hold";
    case KickDecision::Category::Dribble: return "dribble";
    case KickDecision::Category::Pass: return "pass";
    case KickDecision::Category::Shoot: return "shoot";
    case KickDecision::Category::Clear: return "clear";
  }
  return "none";
}

std::string KickDecision::label() const {
  // snprintf rather than string concatenation: GCC 12 warns falsely (-Wrestrict) on the latter.
  char unum[16] = "";
  if (target_unum > 0) std::snprintf(unum, sizeof unum, " %d", target_unum);
  const std::string_view cat = kick_category_name(category);
  const std::size_t n = cat.size() + description.size() + 96;
  std::string out(n, '\0');
  const int len = std::snprintf(out.data(), n, "%.*s%s%s%s%s -> (%.1f, %.1f) dir %.1f speed %.2f",
                                static_cast<int>(cat.size()), cat.data(), unum, description.empty() ? "" : " (",
                                description.c_str(), description.empty() ? "" : ")", target.x, target.y,
                                first_kick_dir, first_kick_speed);
  out.resize(len > 0 ? std::min(static_cast<std::size_t>(len), n - 1) : 0);
  return out;
}

}  // namespace fullback
