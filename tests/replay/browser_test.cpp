// The replay in a real browser: Debian's chromium renders the page of a checked-in trimmed log
// (and its players' belief logs) to PNG, and the pixels are checked where the log says things
// are. Skips, saying why, when chromium is not installed (CHROMIUM names another binary; one
// that does not exist skips too, e.g. CHROMIUM=none).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <fullback/replay/belief_log.h>
#include <fullback/replay/frame_log.h>
#include <fullback/replay/replay_page.h>

#include "png_image.h"

namespace fullback::replay {
namespace {

namespace fs = std::filesystem;
using test::PngImage;
using test::Rgb;

const std::string kData = FULLBACK_REPLAY_TEST_DATA;
constexpr int kWidth = 1000, kHeight = 690;  // the canvas (&size=), at the page's top left

/// The page's field transform (replay_template.html layout()): 5 m margins, a 30 px scoreboard.
struct Transform {
  double scale = std::min(kWidth / 115.0, (kHeight - 30) / 78.0);
  double cx = kWidth / 2.0, cy = 30 + (kHeight - 30) / 2.0;
  int x(double m) const { return static_cast<int>(std::lround(cx + m * scale)); }
  int y(double m) const { return static_cast<int>(std::lround(cy + m * scale)); }
};

std::string chromium() {
  if (const char* c = std::getenv("CHROMIUM"); c && *c) return fs::exists(c) ? c : "";
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(p)) return p;
  return {};
}

/// Pixels within `r` of (x, y) that pass `match`.
int count_near(const PngImage& img, int x, int y, int r, const std::function<bool(Rgb)>& match) {
  int n = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) n += match(img.at(x + dx, y + dy)) ? 1 : 0;
  return n;
}

bool yellow(Rgb c) { return c.r > 200 && c.g > 150 && c.b < 90; }        // left #f4c20d
bool blue(Rgb c) { return c.b > 180 && c.r < 110 && c.g > 90; }          // right #2f7de1
bool goalie_green(Rgb c) { return c.g > 140 && c.r < 80 && c.b > 60 && c.b < 130; }  // #1faa59
bool goalie_red(Rgb c) { return c.r > 160 && c.g < 90 && c.b < 80; }     // #c0392b
bool white(Rgb c) { return c.r > 235 && c.g > 235 && c.b > 235; }
bool magenta(Rgb c) { return c.r > 200 && c.g < 90 && c.b > 200; }       // the believed ball
bool line(Rgb c) { return c.r > 110 && c.g > 110 && c.b > 110; }     // white, antialiased (grass is ~50)
bool grass(Rgb c) { return c.g > c.r + 25 && c.g > c.b + 25; }

class BrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_ = chromium();
    if (browser_.empty())
      GTEST_SKIP() << "chromium is not installed (apt-get install chromium, or FULLBACK_BROWSER_TESTS=ON "
                      "scripts/setup.sh; or set CHROMIUM=/path/to/it): the replay's browser test needs it";
    dir_ = fs::temp_directory_path() / ("replay_browser_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    log_ = load_frame_log(kData + "/match.rcg");
    ASSERT_TRUE(log_.ok) << log_.error;
    beliefs_ = load_belief_dir(kData + "/beliefs");
    ASSERT_FALSE(beliefs_.observers.empty());
    page_ = dir_ / "match.html";
    std::ofstream out(page_);
    write_replay_page(out, log_, &beliefs_, PageOptions{"browser test", "match.rcg"});
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  /// Renders the page at `hash` and reads the screenshot.
  PngImage render(const std::string& hash) {
    const fs::path png = dir_ / ("shot" + std::to_string(++shots_) + ".png");
    const fs::path profile = dir_ / ("profile" + std::to_string(shots_));
    const std::string cmd = "'" + browser_ + "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                            "--disable-background-networking --disable-component-update --disable-sync "
                            "--user-data-dir='" + profile.string() + "' --window-size=1400,760 "
                            "--virtual-time-budget=10000 --screenshot='" + png.string() + "' 'file://" +
                            page_.string() + "#" + hash + "&size=" + std::to_string(kWidth) + "x" +
                            std::to_string(kHeight) + "' >'" + (dir_ / "chromium.log").string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    PngImage img;
    std::string error;
    EXPECT_EQ(rc, 0) << cmd;
    EXPECT_TRUE(read_png(png.string(), img, error)) << error << " (command: " << cmd << ")";
    return img;
  }

  int frame_of(int cycle) const {
    for (int f = 0; f < log_.frames; ++f)
      if (log_.time(f) >= cycle) return f;
    return log_.frames - 1;
  }
  double at_m(int f, int col) const { return log_.at(f, col) / 100.0; }

  std::string browser_;
  fs::path dir_, page_;
  FrameLog log_;
  BeliefSet beliefs_;
  int shots_ = 0;
  Transform tf_;
};

TEST_F(BrowserTest, FieldAnd22PlayersWhereTheLogSays) {
  // The cycle whose closest two players are farthest apart: no player hides another.
  int f = 0;
  double best = -1;
  for (int g = 0; g < log_.frames; ++g) {
    if (frame_of(log_.time(g)) != g) continue;  // #t= shows a cycle's first frame
    double closest = 1e9;
    for (int a = 0; a < FrameLog::kSlots; ++a)
      for (int b = a + 1; b < FrameLog::kSlots; ++b)
        closest = std::min(closest, std::hypot(at_m(g, FrameLog::column(a, FrameLog::X)) - at_m(g, FrameLog::column(b, FrameLog::X)),
                                               at_m(g, FrameLog::column(a, FrameLog::Y)) - at_m(g, FrameLog::column(b, FrameLog::Y))));
    if (closest > best) { best = closest; f = g; }
  }
  ASSERT_GT(best, 1.6) << "every cycle of the test log has two players within 1.6 m";
  const int cycle = log_.time(f);
  const PngImage img = render("t=" + std::to_string(cycle));
  ASSERT_GE(img.width, kWidth);
  // The field: grass, and the white halfway line between the centre circle and the touch line.
  EXPECT_TRUE(grass(img.at(tf_.x(-30), tf_.y(-25))));
  EXPECT_GE(count_near(img, tf_.x(0), tf_.y(-28), 1, line), 2);
  EXPECT_GE(count_near(img, tf_.x(-52.5), tf_.y(25), 1, line), 2);  // the left goal line
  int drawn = 0;
  for (int s = 0; s < FrameLog::kSlots; ++s) {
    ASSERT_GE(log_.at(f, FrameLog::column(s, FrameLog::State)), 0) << "slot " << s << " absent in the test log";
    const bool goalie = (log_.at(f, FrameLog::column(s, FrameLog::State)) & 0x8) != 0;
    const auto colour = s < 11 ? (goalie ? goalie_green : yellow) : (goalie ? goalie_red : blue);
    const int x = tf_.x(at_m(f, FrameLog::column(s, FrameLog::X))), y = tf_.y(at_m(f, FrameLog::column(s, FrameLog::Y)));
    const int n = count_near(img, x, y, 4, colour);
    EXPECT_GE(n, 12) << "slot " << s << " at pixel (" << x << ", " << y << ")";
    drawn += n >= 12;
  }
  EXPECT_EQ(drawn, 22);
}

TEST_F(BrowserTest, CycleInTheUrlPutsTheBallWhereTheLogSays) {
  // Two cycles whose balls are apart: each screenshot has the ball at its own place only.
  const int f1 = frame_of(log_.time(0) + 10);
  int f2 = f1;
  for (int f = f1; f < log_.frames; ++f)
    if (std::hypot(at_m(f, 1) - at_m(f1, 1), at_m(f, 2) - at_m(f1, 2)) > 4) { f2 = f; break; }
  ASSERT_NE(f2, f1) << "the test log's ball never moves 4 m";
  const PngImage a = render("t=" + std::to_string(log_.time(f1)));
  const PngImage b = render("t=" + std::to_string(log_.time(f2)));
  const int x1 = tf_.x(at_m(f1, 1)), y1 = tf_.y(at_m(f1, 2)), x2 = tf_.x(at_m(f2, 1)), y2 = tf_.y(at_m(f2, 2));
  EXPECT_GE(count_near(a, x1, y1, 2, white), 6) << "ball at cycle " << log_.time(f1);
  EXPECT_GE(count_near(b, x2, y2, 2, white), 6) << "ball at cycle " << log_.time(f2);
  EXPECT_LE(count_near(a, x2, y2, 2, white), 1);
  EXPECT_LE(count_near(b, x1, y1, 2, white), 1);
}

TEST_F(BrowserTest, BeliefOverlayDrawsTheBelievedBallWhereTheBeliefFileSays) {
  // An observer's record with a fresh ball estimate away from him and from the true ball.
  using O = ObserverBeliefs;
  const ObserverBeliefs* obs = nullptr;
  int rec = -1, f = -1;
  for (const auto& o : beliefs_.observers) {
    for (int r = 0; r < o.records && rec < 0; ++r) {
      const auto v = [&](int c) { return o.values[static_cast<std::size_t>(r) * O::kColumns + c]; };
      const int fr = frame_of(v(O::Time));
      if (log_.time(fr) != v(O::Time) || v(O::BallCount) > 2) continue;
      // The page shows the record of the frame's cycle; a stopped cycle has several frames.
      if (fr + 1 < log_.frames && log_.time(fr + 1) == v(O::Time)) continue;
      const double bx = v(O::BallX) / 100.0, by = v(O::BallY) / 100.0;
      const double sx = at_m(fr, FrameLog::column(o.slot(), FrameLog::X)), sy = at_m(fr, FrameLog::column(o.slot(), FrameLog::Y));
      if (std::hypot(bx - sx, by - sy) < 4 || std::hypot(bx - at_m(fr, 1), by - at_m(fr, 2)) < 0.8) continue;
      bool clear = true;  // no player drawn over it
      for (int s = 0; s < FrameLog::kSlots; ++s)
        clear &= std::hypot(bx - at_m(fr, FrameLog::column(s, FrameLog::X)), by - at_m(fr, FrameLog::column(s, FrameLog::Y))) > 2.5;
      if (clear) { obs = &o; rec = r; f = fr; }
    }
    if (obs) break;
  }
  ASSERT_NE(obs, nullptr) << "no belief record with a fresh ball estimate away from the ball in the test data";
  const auto v = [&](int c) { return obs->values[static_cast<std::size_t>(rec) * O::kColumns + c]; };
  const int bx = tf_.x(v(O::BallX) / 100.0), by = tf_.y(v(O::BallY) / 100.0);
  const std::string t = "t=" + std::to_string(log_.time(f));
  const PngImage with = render(t + "&p=" + obs->id());
  const PngImage without = render(t + "&p=" + obs->id() + "&b=0");
  EXPECT_GE(count_near(with, bx, by, 2, magenta), 8) << obs->id() << " at cycle " << log_.time(f);
  EXPECT_EQ(count_near(without, bx, by, 2, magenta), 0);
}

}  // namespace
}  // namespace fullback::replay
