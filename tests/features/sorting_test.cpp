// The ten sortings of Table 4 on a scene whose orders are the paper's own examples.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include <fullback/sdk/features/extractor.h>
#include <fullback/sdk/features/sorting.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using namespace fullback::features;

// Kicker #5 and teammates #3, #4, #8, #9 (the paper's Fig. 3 shows five players of a team).
// Positions found so that every example holds that can hold in one scene (see AK below).
testkit::Scenario paper_scene() {
  testkit::Scenario s = testkit::Scenario{}.self(5, {5.7, -2.0}, 0.0).ball({6.2, -2.0});
  s.teammate(3, {-11.0, 20.7}).teammate(4, {-27.1, -2.9}).teammate(8, {7.2, 3.5}).teammate(9, {47.3, -0.1});
  // Opponents in the same places mirrored, so their orders are checkable too.
  s.opponent(3, {11.0, -20.7}).opponent(4, {27.1, 2.9}).opponent(8, {-7.2, -3.5}).opponent(9, {-47.3, 0.1});
  return s;
}

std::vector<int> unums(Sorting s, Team team = Team::Ours) {
  std::vector<float> f(kFeatureCount);
  extract_features(paper_scene().view(), f);
  std::array<int, kSlotsPerTeam> order{};
  sort_team(f, team, s, order);
  std::vector<int> out;
  for (int slot : order)
    if (f[static_cast<std::size_t>(column(team, slot, kMaskPresent))] > 0.5f)
      out.push_back(static_cast<int>(f[static_cast<std::size_t>(column(team, slot, kUnum))]));
  return out;
}

TEST(Sorting, NamesRoundTrip) {
  for (int i = 0; i < kSortingCount; ++i) EXPECT_EQ(parse_sorting(sorting_name(static_cast<Sorting>(i))), static_cast<Sorting>(i));
  EXPECT_EQ(sorting_name(Sorting::UnumFk), "unum_fk");
  EXPECT_EQ(parse_sorting("X"), std::nullopt) << "names are lower case";
}

TEST(Sorting, PaperExamples) {
  using V = std::vector<int>;
  EXPECT_EQ(unums(Sorting::X), (V{9, 8, 5, 3, 4}));
  EXPECT_EQ(unums(Sorting::XFk), (V{5, 9, 8, 3, 4}));
  EXPECT_EQ(unums(Sorting::Unum), (V{3, 4, 5, 8, 9}));
  EXPECT_EQ(unums(Sorting::UnumFk), (V{5, 3, 4, 8, 9}));
  EXPECT_EQ(unums(Sorting::Afc), (V{4, 5, 9, 8, 3}));
  EXPECT_EQ(unums(Sorting::AfcFk), (V{5, 4, 9, 8, 3}));
  EXPECT_EQ(unums(Sorting::AkFk), (V{5, 4, 9, 8, 3}));
  EXPECT_EQ(unums(Sorting::Akg), (V{9, 4, 5, 3, 8}));
  EXPECT_EQ(unums(Sorting::AkgFk), (V{5, 9, 4, 3, 8}));
  // The paper's AK example is 4 5 9 8 3: the kicker second. The kicker's direction to itself
  // is undefined; we define it as 0 deg (atan2(0, 0)), and in [0, 360) nothing sorts before
  // 0, so AK always puts the kicker first and equals AK_FK here. No scene can give the
  // paper's AK order under any one convention for the kicker's own key that also keeps AFC's
  // and AKG's examples (all three use the same [0, 360) directions): it is the one example
  // that cannot hold. The others' order is the paper's (4 9 8 3 after the kicker).
  EXPECT_EQ(unums(Sorting::Ak), (V{5, 4, 9, 8, 3}));
}

TEST(Sorting, PerTeamWithEmptySlotsLast) {
  using V = std::vector<int>;
  // Opponents mirrored: descending x is the reverse of ours, and _fk changes nothing for them.
  EXPECT_EQ(unums(Sorting::X, Team::Theirs), (V{4, 3, 8, 9}));
  EXPECT_EQ(unums(Sorting::XFk, Team::Theirs), (V{4, 3, 8, 9}));
  EXPECT_EQ(unums(Sorting::Unum, Team::Theirs), (V{3, 4, 8, 9}));
  std::vector<float> f(kFeatureCount);
  extract_features(paper_scene().view(), f);
  std::array<int, kSlotsPerTeam> order{};
  sort_team(f, Team::Ours, Sorting::X, order);
  // Slots 0, 1, 5, 6, 9, 10 are empty: after the five players, in canonical order.
  EXPECT_EQ(order[5], 0);
  EXPECT_EQ(order[6], 1);
  EXPECT_EQ(order[10], 10);
}

TEST(Sorting, ApplySortingMovesWholeSlotsAndTargetIndexFollows) {
  std::vector<float> f(kFeatureCount), g(kFeatureCount);
  extract_features(paper_scene().view(), f);
  apply_sorting(f, Sorting::X, g);
  // Position 0 is #9's whole slot, masks included.
  const auto same = [](float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
  for (int i = 0; i < kTeammateSlotWidth; ++i)
    EXPECT_TRUE(same(g[static_cast<std::size_t>(slot_begin(Team::Ours, 0) + i)], f[static_cast<std::size_t>(slot_begin(Team::Ours, 8) + i)])) << i;
  for (int i = 0; i < kGlobalWidth; ++i) EXPECT_TRUE(same(g[static_cast<std::size_t>(i)], f[static_cast<std::size_t>(i)])) << i;
  EXPECT_EQ(target_index(f, Sorting::X, 9), 0);
  EXPECT_EQ(target_index(f, Sorting::X, 4), 4);
  EXPECT_EQ(target_index(f, Sorting::XFk, 5), 0);
  EXPECT_EQ(target_index(f, Sorting::Unum, 8), 3);
  EXPECT_EQ(target_index(f, Sorting::Unum, 7), -1) << "#7 is not seen";
  EXPECT_EQ(target_index(f, Sorting::Unum, 0), -1);
}

}  // namespace
