#include <fullback/sdk/features/sorting.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace fullback::features {

namespace {

constexpr std::array<std::string_view, kSortingCount> kNames{"x", "x_fk", "unum", "unum_fk", "afc",
                                                             "afc_fk", "ak", "ak_fk", "akg", "akg_fk"};

// Direction of (dx, dy) in degrees, [0, 360); 0 for the zero vector. Python mirrors this exactly.
double dir360(double dx, double dy) {
  if (dx == 0.0 && dy == 0.0) return 0.0;
  double a = std::atan2(dy, dx) * (180.0 / M_PI);
  if (a < 0.0) a += 360.0;
  return a;
}

double at(std::span<const float> f, int c) { return static_cast<double>(f[static_cast<std::size_t>(c)]); }

bool present(std::span<const float> f, Team t, int slot) { return at(f, column(t, slot, kMaskPresent)) > 0.5; }

}  // namespace

std::string_view sorting_name(Sorting s) {
  const auto i = static_cast<std::size_t>(s);
  return i < kNames.size() ? kNames[i] : "?";
}

std::optional<Sorting> parse_sorting(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<Sorting>(i);
  return std::nullopt;
}

void sort_team(std::span<const float> f, Team team, Sorting s, std::span<int, kSlotsPerTeam> order) {
  const int base = static_cast<int>(s) / 2;  // 0 x, 1 unum, 2 afc, 3 ak, 4 akg
  const bool fk = static_cast<int>(s) % 2 == 1 && team == Team::Ours;
  // The holder: the teammate slot marked is_kicker.
  double kx = 0.0, ky = 0.0;
  for (int slot = 0; slot < kSlotsPerTeam; ++slot) {
    if (present(f, Team::Ours, slot) && at(f, column(Team::Ours, slot, kIsKicker)) > 0.5) {
      kx = at(f, column(Team::Ours, slot, kX));
      ky = at(f, column(Team::Ours, slot, kY));
      break;
    }
  }
  struct Key {
    int group;     // 0 holder first (fk), 1 present, 2 empty
    double key;
    int slot;
  };
  std::array<Key, kSlotsPerTeam> keys{};
  for (int slot = 0; slot < kSlotsPerTeam; ++slot) {
    Key& k = keys[static_cast<std::size_t>(slot)];
    k.slot = slot;
    if (!present(f, team, slot)) { k.group = 2; k.key = 0.0; continue; }
    const bool kicker = team == Team::Ours && at(f, column(team, slot, kIsKicker)) > 0.5;
    k.group = fk && kicker ? 0 : 1;
    const double x = at(f, column(team, slot, kX)), y = at(f, column(team, slot, kY));
    switch (base) {
      case 0: k.key = -x; break;
      case 1: k.key = at(f, column(team, slot, kMaskUnum)) > 0.5 ? at(f, column(team, slot, kUnum)) : 1e9; break;
      case 2: k.key = dir360(0.0 - x, 0.0 - y); break;
      case 3: k.key = dir360(kx - x, ky - y); break;
      default: k.key = dir360((team == Team::Ours ? 52.5 : -52.5) - x, 0.0 - y); break;
    }
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    if (a.group != b.group) return a.group < b.group;
    if (a.key != b.key) return a.key < b.key;
    return a.slot < b.slot;
  });
  for (int i = 0; i < kSlotsPerTeam; ++i) order[static_cast<std::size_t>(i)] = keys[static_cast<std::size_t>(i)].slot;
}

void apply_sorting(std::span<const float> f, Sorting s, std::span<float> out) {
  std::copy(f.begin(), f.begin() + kGlobalWidth, out.begin());
  std::array<int, kSlotsPerTeam> order{};
  for (Team t : {Team::Ours, Team::Theirs}) {
    sort_team(f, t, s, order);
    const int w = slot_width(t);
    for (int i = 0; i < kSlotsPerTeam; ++i) {
      const auto src = f.begin() + slot_begin(t, order[static_cast<std::size_t>(i)]);
      std::copy(src, src + w, out.begin() + slot_begin(t, i));
    }
  }
}

int target_index(std::span<const float> f, Sorting s, int target_unum) {
  if (target_unum < 1 || target_unum > 11) return -1;
  std::array<int, kSlotsPerTeam> order{};
  sort_team(f, Team::Ours, s, order);
  for (int i = 0; i < kSlotsPerTeam; ++i) {
    const int slot = order[static_cast<std::size_t>(i)];
    if (present(f, Team::Ours, slot) && at(f, column(Team::Ours, slot, kMaskUnum)) > 0.5 &&
        static_cast<int>(at(f, column(Team::Ours, slot, kUnum))) == target_unum)
      return i;
  }
  return -1;
}

}  // namespace fullback::features
