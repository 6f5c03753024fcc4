// Each broken-on-purpose plugin fails at its own stage, with a message naming the file.
#include <gtest/gtest.h>

#include <fullback/plugin_host/plugin_registry.h>
#include <fullback/testkit/run_decision.h>

#include "temp_dir.h"

namespace {

using namespace fullback;
using namespace fullback::host;

PluginRegistry fixtures() { return PluginRegistry({.search_dirs = {FIXTURE_DIR}, .unload = false, .add_default_dirs = false}); }

// Runs `f`, expecting a PluginLoadError at `stage`; returns its message.
template <class F>
std::string load_error(F&& f, LoadStage stage) {
  try {
    f();
  } catch (const PluginLoadError& e) {
    EXPECT_EQ(load_stage_name(e.stage()), load_stage_name(stage)) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no PluginLoadError";
  return {};
}

TEST(LoadErrors, MissingNameListsTheDirectoriesSearched) {
  auto reg = PluginRegistry({.search_dirs = {FIXTURE_DIR, "/nonexistent/plugins"}, .unload = false, .add_default_dirs = false});
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "nosuch"); }, LoadStage::NotFound);
  EXPECT_EQ(msg, std::string("fullback-kick-nosuch.so: no kick plugin 'nosuch' (searched: ") + FIXTURE_DIR + ", /nonexistent/plugins)");
}

TEST(LoadErrors, MissingPath) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "/nonexistent/fullback-kick-x.so"); }, LoadStage::NotFound);
  EXPECT_EQ(msg, "fullback-kick-x.so: no such file: /nonexistent/fullback-kick-x.so");
}

TEST(LoadErrors, JunkFileIsNotLoadable) {
  test::TempDir dir;
  const auto junk = dir.write("fullback-kick-junk.so", "not an ELF");
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load_file(junk); }, LoadStage::NotLoadable);
  EXPECT_NE(msg.find("fullback-kick-junk.so: cannot load: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("file too short"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("Bad file descriptor"), std::string::npos) << "Boost's errc suffix should be dropped: " << msg;
}

TEST(LoadErrors, UndefinedSymbolFailsAtLoadNotMidMatch) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Move, "undefined_symbol"); }, LoadStage::NotLoadable);
  EXPECT_NE(msg.find("undefined symbol: fixture_function_nobody_defines"), std::string::npos) << msg;
}

TEST(LoadErrors, NoEntrySymbol) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "no_symbol"); }, LoadStage::NotAPlugin);
  EXPECT_EQ(msg, "fullback-kick-no_symbol.so: not a Fullback plugin: it exports no 'fullback_plugin_v1' symbol "
                 "(was it built with FULLBACK_PLUGIN / fullback_add_plugin?)");
}

TEST(LoadErrors, NullDescriptor) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "null_descriptor"); }, LoadStage::NotAPlugin);
  EXPECT_EQ(msg, "fullback-kick-null_descriptor.so: fullback_plugin_v1 returned no descriptor");
}

TEST(LoadErrors, DescriptorSize) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "bad_size"); }, LoadStage::DescriptorSize);
  EXPECT_EQ(msg, "fullback-kick-bad_size.so: descriptor is 12 bytes, host expects " + std::to_string(sizeof(PluginDescriptor)) +
                     " (built against an incompatible SDK)");
}

std::string host_version() {
  return std::to_string(FULLBACK_SDK_VERSION_MAJOR) + "." + std::to_string(FULLBACK_SDK_VERSION_MINOR) + "." +
         std::to_string(FULLBACK_SDK_VERSION_PATCH);
}

TEST(LoadErrors, OldSdk) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "old_sdk"); }, LoadStage::SdkVersion);
  const std::string old = FULLBACK_SDK_VERSION_MINOR == 0 ? "0.0.9" : "0." + std::to_string(FULLBACK_SDK_VERSION_MINOR - 1) + "." + std::to_string(FULLBACK_SDK_VERSION_PATCH);
  EXPECT_EQ(msg, "fullback-kick-old_sdk.so: built for SDK " + old + ", host provides " + host_version() +
                     " (same major.minor required before 1.0)");
}

TEST(LoadErrors, NewSdk) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "new_sdk"); }, LoadStage::SdkVersion);
  const std::string newer = std::to_string(FULLBACK_SDK_VERSION_MAJOR) + "." + std::to_string(FULLBACK_SDK_VERSION_MINOR + 1) + "." +
                            std::to_string(FULLBACK_SDK_VERSION_PATCH);
  EXPECT_EQ(msg, "fullback-kick-new_sdk.so: built for SDK " + newer + ", host provides " + host_version() +
                     " (same major.minor required before 1.0)");
}

TEST(LoadErrors, BuildTag) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "bad_tag"); }, LoadStage::BuildTag);
  EXPECT_EQ(msg, "fullback-kick-bad_tag.so: built with 'clang-99 cxx11abi=0 rtti exceptions sse', host was built with '" +
                     std::string(host_build_tag()) + "'");
}

TEST(LoadErrors, WrongKindByPath) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, FIXTURE_DIR "/fullback-view-fixture_view.so"); }, LoadStage::WrongKind);
  EXPECT_EQ(msg, "fullback-view-fixture_view.so: is a view plugin, expected a kick plugin");
}

TEST(LoadErrors, NameInsideDiffersFromFileName) {
  auto reg = fixtures();
  const auto msg = load_error([&] { reg.load(PluginKind::Kick, "misnamed"); }, LoadStage::WrongKind);
  EXPECT_EQ(msg, "fullback-kick-misnamed.so: declares the name 'other_name', expected 'misnamed'");
}

TEST(LoadErrors, FactoryThrows) {
  auto reg = fixtures();
  testkit::TestContext ctx;
  auto lib = reg.load(PluginKind::Kick, "throwing_create");
  const auto msg = load_error([&] { reg.create<KickBehaviour>(lib, ctx, Params{}); }, LoadStage::FactoryThrew);
  EXPECT_EQ(msg, "fullback-kick-throwing_create.so: creating kick plugin 'throwing_create' threw: model file missing");
}

TEST(LoadErrors, ParamOutOfRange) {
  auto reg = fixtures();
  testkit::TestContext ctx;
  auto lib = reg.load(PluginKind::Kick, "strict_params");
  const auto p = Params::from_toml("depth = 3\npower = 150\n", "config/roles/back.toml");
  const auto msg = load_error([&] { reg.create<KickBehaviour>(lib, ctx, p); }, LoadStage::BadParams);
  EXPECT_EQ(msg, "config/roles/back.toml:2:9: key 'power' for kick plugin 'strict_params' = 150 is out of range [0, 100]");
}

TEST(LoadErrors, ParamWrongType) {
  auto reg = fixtures();
  testkit::TestContext ctx;
  auto lib = reg.load(PluginKind::Kick, "strict_params");
  const auto p = Params::from_toml("depth = 2.5\n", "back.toml");
  const auto msg = load_error([&] { reg.create<KickBehaviour>(lib, ctx, p); }, LoadStage::BadParams);
  EXPECT_EQ(msg, "back.toml:1:9: key 'depth' for kick plugin 'strict_params' must be an integer (got float)");
}

TEST(LoadErrors, UnknownParamListsKnownOnes) {
  auto reg = fixtures();
  testkit::TestContext ctx;
  auto lib = reg.load(PluginKind::Kick, "strict_params");
  const auto p = Params::from_toml("depth = 2\n\n\n\n\n\n\n\n\n\n\n\n\n  powr = 80\n", "config/roles/back.toml");
  const auto msg = load_error([&] { reg.create<KickBehaviour>(lib, ctx, p); }, LoadStage::BadParams);
  EXPECT_EQ(msg, "config/roles/back.toml:14:3: unknown key 'powr' for kick plugin 'strict_params' (known: power, depth)");
}

TEST(LoadErrors, LibraryIsOpenedOncePerRegistry) {
  auto reg = fixtures();
  auto a = reg.load(PluginKind::Kick, "strict_params");
  auto b = reg.load_file(FIXTURE_DIR "/../fixtures/fullback-kick-strict_params.so");
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(a->info().params.size(), 2u);
  EXPECT_EQ(a->info().params[0].name, "power");
}

}  // namespace
