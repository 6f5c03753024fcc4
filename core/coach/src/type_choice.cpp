#include <fullback/coach/type_choice.h>

#include <algorithm>
#include <limits>

namespace fullback::coach {

const char* want_name(TypeWant w) {
  switch (w) {
    case TypeWant::Speed: return "speed";
    case TypeWant::Stamina: return "stamina";
    case TypeWant::Default: return "default";
  }
  return "?";
}

namespace {

int choose_fastest(std::span<const TypeProfile> types, const TypeBudget& budget, double tolerance) {
  double top = -1;
  for (const auto& t : types)
    if (budget.available(t.id)) top = std::max(top, t.real_speed_max);
  if (top < 0) return -1;
  int best = -1;
  for (const auto& t : types) {
    if (!budget.available(t.id) || t.real_speed_max < top - tolerance) continue;
    if (best < 0) { best = t.id; continue; }
    const TypeProfile& b = types[static_cast<std::size_t>(best)];
    if (t.cycles_to_top_speed != b.cycles_to_top_speed) {
      if (t.cycles_to_top_speed < b.cycles_to_top_speed) best = t.id;
    } else if (t.stamina_per_metre < b.stamina_per_metre) {
      best = t.id;
    }
  }
  return best;
}

// Maps v from [lo, hi] onto [0, 1]; 0 when all candidates are equal.
double unit(double v, double lo, double hi) { return hi > lo ? (v - lo) / (hi - lo) : 0.0; }

int choose_enduring(std::span<const TypeProfile> types, const TypeBudget& budget, const ChoiceSettings& s) {
  int best = -1;
  double best_score = -std::numeric_limits<double>::infinity();
  for (const auto& t : types) {
    if (!budget.available(t.id)) continue;
    // Normalised over the whole type set, so that scores do not drift as types are taken.
    const double score = stamina_score(t, types, s);
    if (score > best_score + 1e-12) {
      best_score = score;
      best = t.id;
    }
  }
  return best;
}

}  // namespace

double stamina_score(const TypeProfile& t, std::span<const TypeProfile> all, const ChoiceSettings& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double spm_lo = inf, spm_hi = -inf, ka_lo = inf, ka_hi = -inf, v_lo = inf, v_hi = -inf;
  for (const auto& p : all) {
    spm_lo = std::min(spm_lo, p.stamina_per_metre), spm_hi = std::max(spm_hi, p.stamina_per_metre);
    ka_lo = std::min(ka_lo, p.kickable_area), ka_hi = std::max(ka_hi, p.kickable_area);
    v_lo = std::min(v_lo, p.real_speed_max), v_hi = std::max(v_hi, p.real_speed_max);
  }
  return s.stamina_weight * (1.0 - unit(t.stamina_per_metre, spm_lo, spm_hi)) + s.kick_weight * unit(t.kickable_area, ka_lo, ka_hi) +
         s.speed_weight * unit(t.real_speed_max, v_lo, v_hi);
}

int choose_type(TypeWant want, std::span<const TypeProfile> types, const TypeBudget& budget, const ChoiceSettings& s) {
  // Profiles are indexed by type id; anything else is a caller bug we refuse quietly.
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i].id != static_cast<int>(i)) return -1;
  switch (want) {
    case TypeWant::Default:
      if (budget.available(0)) return 0;
      return choose_enduring(types, budget, s);
    case TypeWant::Speed: return choose_fastest(types, budget, s.speed_tolerance);
    case TypeWant::Stamina: return choose_enduring(types, budget, s);
  }
  return -1;
}

std::array<int, 12> plan_types(std::span<const TypeProfile> types, TypeBudget budget, const ChoiceSettings& s) {
  std::array<int, 12> plan;
  plan.fill(-1);
  for (const int unum : full_order(s.order)) {
    const int t = choose_type(s.want[static_cast<std::size_t>(unum)], types, budget, s);
    plan[static_cast<std::size_t>(unum)] = t;
    if (t >= 0) --budget.left[static_cast<std::size_t>(t)];
  }
  return plan;
}

std::vector<int> full_order(std::span<const int> first) {
  std::vector<int> order;
  for (const int u : first)
    if (u >= 1 && u <= 11 && std::find(order.begin(), order.end(), u) == order.end()) order.push_back(u);
  for (int u = 1; u <= 11; ++u)
    if (std::find(order.begin(), order.end(), u) == order.end()) order.push_back(u);
  return order;
}

}  // namespace fullback::coach
