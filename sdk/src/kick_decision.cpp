#include <fullback/sdk/kick_decision.h>

#include <algorithm>
#include <array>
#include <cstdio>

namespace fullback {

namespace {
constexpr std::array<std::string_view, 9> kDescriptionNames{"none",    "direct pass", "lead pass", "through pass", "cross",
                                                            "dribble", "hold",        "shoot",     "clear"};
}  // namespace

std::string_view kick_category_name(KickCategory c) {
  switch (c) {
    case KickCategory::None: return "none";
    case KickCategory::Hold: return "hold";
    case KickCategory::Dribble: return "dribble";
    case KickCategory::Pass: return "pass";
    case KickCategory::Shoot: return "shoot";
    case KickCategory::Clear: return "clear";
  }
  return "none";
}

std::string_view kick_description_name(KickDescription d) {
  const auto i = static_cast<std::size_t>(d);
  return i < kDescriptionNames.size() ? kDescriptionNames[i] : "none";
}

std::optional<KickDescription> parse_kick_description(std::string_view name) {
  for (std::size_t i = 0; i < kDescriptionNames.size(); ++i)
    if (kDescriptionNames[i] == name) return static_cast<KickDescription>(i);
  return std::nullopt;
}

KickCategory kick_description_category(KickDescription d) {
  switch (d) {
    case KickDescription::None: return KickCategory::None;
    case KickDescription::DirectPass:
    case KickDescription::LeadPass:
    case KickDescription::ThroughPass:
    case KickDescription::Cross: return KickCategory::Pass;
    case KickDescription::Dribble: return KickCategory::Dribble;
    case KickDescription::Hold: return KickCategory::Hold;
    case KickDescription::Shoot: return KickCategory::Shoot;
    case KickDescription::Clear: return KickCategory::Clear;
  }
  return KickCategory::None;
}

std::string KickDecision::label() const {
  // snprintf rather than string concatenation: GCC 12 warns falsely (-Wrestrict) on the latter.
  char unum[16] = "";
  if (target_unum > 0) std::snprintf(unum, sizeof unum, " %d", target_unum);
  const std::string_view cat = kick_category_name(category);
  const std::string_view desc = description == KickDescription::None ? std::string_view{} : kick_description_name(description);
  const std::size_t n = cat.size() + desc.size() + 96;
  std::string out(n, '\0');
  const int len = std::snprintf(out.data(), n, "%.*s%s%s%.*s%s -> (%.1f, %.1f) dir %.1f speed %.2f", static_cast<int>(cat.size()),
                                cat.data(), unum, desc.empty() ? "" : " (", static_cast<int>(desc.size()), desc.data(),
                                desc.empty() ? "" : ")", target.x, target.y, first_kick_dir, first_kick_speed);
  out.resize(len > 0 ? std::min(static_cast<std::size_t>(len), n - 1) : 0);
  return out;
}

}  // namespace fullback
