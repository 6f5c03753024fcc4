#include <gtest/gtest.h>

#include <fullback/sdk/plugin_params.h>

namespace {

using namespace fullback;

Params parse(const char* text) { return Params::from_toml(text, "/cfg/roles/r.toml", "kick plugin 'k'"); }

std::string error_of(const auto& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Params, TypedReadsWithFallbacks) {
  const Params p = parse("power = 80\nname = \"x\"\nflag = true\nxs = [1, 2.5]\nn = 3\n");
  EXPECT_DOUBLE_EQ(p.get<double>("power"), 80.0) << "integers read as double";
  EXPECT_EQ(p.get<std::string>("name"), "x");
  EXPECT_TRUE(p.get<bool>("flag"));
  EXPECT_EQ(p.get<std::vector<double>>("xs"), (std::vector<double>{1, 2.5}));
  EXPECT_EQ(p.get<int>("n", {.min = 1, .max = 5}), 3);
  EXPECT_DOUBLE_EQ(p.get<double>("absent", {.fallback = 7.5}), 7.5);
  EXPECT_NO_THROW(p.check_all_read());
}

TEST(Params, Errors) {
  const Params p = parse("power = 80\nratio = 0.5\nxs = [1, 200]\n");
  EXPECT_EQ(error_of([&] { p.get<double>("missing"); }), "/cfg/roles/r.toml:1:1: key 'missing' for kick plugin 'k' is required but missing");
  EXPECT_EQ(error_of([&] { p.get<int>("ratio"); }), "/cfg/roles/r.toml:2:9: key 'ratio' for kick plugin 'k' must be an integer (got float)");
  EXPECT_EQ(error_of([&] { p.get<std::string>("power"); }), "/cfg/roles/r.toml:1:9: key 'power' for kick plugin 'k' must be a string (got integer)");
  EXPECT_EQ(error_of([&] { p.get<std::vector<double>>("xs", {.max = 100}); }),
            "/cfg/roles/r.toml:3:6: key 'xs' for kick plugin 'k' = 200 is out of range [-inf, 100]");
  EXPECT_EQ(error_of([] { parse("a = = 1"); }).rfind("/cfg/roles/r.toml:1:", 0), 0u);
}

TEST(Params, UnreadKeysAreUnknown) {
  const Params p = parse("power = 1\ndepht = 2\n");
  p.get<double>("power");
  EXPECT_EQ(error_of([&] { p.check_all_read({"power", "depth"}); }),
            "/cfg/roles/r.toml:2:1: unknown key 'depht' for kick plugin 'k' (known: power, depth)");
}

TEST(Params, PathsResolveAgainstTheirFile) {
  const Params p = parse("model = \"../models/a.txt\"\nabs = \"/x/y\"\n");
  EXPECT_EQ(p.get_path("model"), "/cfg/models/a.txt");
  EXPECT_EQ(p.get_path("abs"), "/x/y");
}

}  // namespace
