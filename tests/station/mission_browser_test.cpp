// The operator's page in a real browser during a real mission (issue 16): headless Chromium
// (Debian's chromium) loads the page of a two-robot testroom mission run against the simulator
// in this process, and the test judges the screenshots' pixels: the map drawn (free floor and
// walls), each robot's marker at its pose, the selected robot's scan. Then the operator pauses
// the robot and ends the mission with the page's own buttons. The page's error log and the
// browser's console stay empty. Skipped, saying why, where Chromium is absent.
// MANIFOLD_WEB_SCREENSHOTS=DIR keeps the screenshots there, to look at.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "chromium.h"
#include "sim_fixture.h"
#include "station/mission.h"
#include "support/files.h"

// ThreadSanitizer: GDAL (under OpenCV's imread, used by config::LoadWorld) takes its locks in an
// order TSan reports as a potential deadlock; not manifold's code (as in mission_test.cpp).
extern "C" const char* __tsan_default_suppressions() { return "deadlock:libgdal.so\n"; }

namespace manifold::station {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using web::testing::Chromium;

constexpr int kWidth = 1280, kHeight = 800;
constexpr const char* kToken = "browser-mission-token";
// The page's colours (app.js ROBOT_COLOURS, the scan) and the map's free and wall colours.
const cv::Vec3b kRobotBgr[] = {{180, 119, 31}, {46, 87, 228}};
const cv::Vec3b kScanBgr{31, 59, 255};
const cv::Vec3b kFreeBgr{255, 255, 255};
const cv::Vec3b kWallBgr{48, 36, 31};

cv::Mat Mask(const cv::Mat& bgr, cv::Vec3b colour, int tolerance) {
  cv::Mat mask;
  cv::inRange(bgr,
              cv::Scalar(std::max(0, colour[0] - tolerance), std::max(0, colour[1] - tolerance),
                         std::max(0, colour[2] - tolerance)),
              cv::Scalar(std::min(255, colour[0] + tolerance), std::min(255, colour[1] + tolerance),
                         std::min(255, colour[2] + tolerance)),
              mask);
  return mask;
}

// Each robot's pose on screen (CSS pixels), from the view the page holds and its camera, and
// the number of views the page had received.
const char* kRobotsOnScreen = R"((() => {
  const canvas = document.getElementById('map'), c = canvas.getBoundingClientRect();
  const m = manifold, k = devicePixelRatio;
  const at = m.view.robots.map((r) => r.pose ?
    [c.left + (canvas.width / 2 + (r.pose[0] - m.camera.x) * m.camera.scale) / k,
     c.top + (canvas.height / 2 - (r.pose[1] - m.camera.y) * m.camera.scale) / k] : [-1, -1]);
  return [m.viewsReceived, m.framesDrawn].concat(...at);
})())";

// The page's socket messages kept aside (its handler swapped), then handed to it in order.
const char* kHoldMessages = R"((() => {
  const s = manifold.socket, held = [];
  const handler = s.onmessage;
  s.onmessage = (e) => held.push(e);
  manifold.testRelease = () => { s.onmessage = handler; held.forEach((e) => handler(e)); };
  return true;
})())";
const char* kReleaseMessages = "(() => { manifold.testRelease(); return true; })()";

class MissionBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    binary_ = web::testing::FindChromium();
    if (!binary_) {
      GTEST_SKIP() << "no Chromium at /usr/bin/chromium (Debian package chromium, installed by "
                      "scripts/setup.sh; or set MANIFOLD_CHROMIUM)";
    }
    cv::setNumThreads(0);  // OpenCV's own threads are not instrumented for ThreadSanitizer
    dir_ = manifold::testing::FreshTestDir("mission_browser");
  }

  cv::Mat Screenshot(Chromium& chromium, const std::string& name) {
    auto png = chromium.Screenshot();
    EXPECT_TRUE(png.ok());
    if (!png.ok()) return {};
    if (const char* dir = std::getenv("MANIFOLD_WEB_SCREENSHOTS"); dir != nullptr) {
      fs::create_directories(dir);
      std::ofstream(std::string(dir) + "/" + name + ".png", std::ios::binary) << *png;
    }
    return cv::imdecode(std::vector<std::uint8_t>(png->begin(), png->end()), cv::IMREAD_COLOR);
  }

  // Chromium is gone by then (the test's own object): its profile goes too, pass or fail.
  void TearDown() override {
    if (!profile_.empty()) fs::remove_all(profile_);
  }

  std::optional<std::string> binary_;
  fs::path dir_;
  fs::path profile_;
};

TEST_F(MissionBrowserTest, ThePageDrawsTheLiveMissionAndItsButtonsActOnIt) {
  manifold::testing::Simulator sim(2.0, "");
  OperatorViewOptions web;
  web.server.port = 0;
  web.server.token = kToken;
  OperatorView view(web);
  ASSERT_TRUE(view.Start().ok());
  MissionOptions o = manifold::testing::TestMission(sim.port(), dir_ / "out", 2,
                                                    1000.0);  // the page's End button ends it
  o.config.autosave_period_s = 8.0;  // loop closures to show
  o.config.status_period_s = 5.0;
  o.web = &view;
  std::atomic<bool> stop{false};
  o.stop = &stop;
  Result<MissionSummary> result = Error{"not run", "test"};
  std::thread mission([&] { result = RunMission(o); });
  struct JoinAtExit {
    std::thread& t;
    std::atomic<bool>& stop;
    ~JoinAtExit() {
      if (t.joinable()) {  // a failed assertion left the mission running: end it
        stop = true;
        t.join();
      }
    }
  } join{mission, stop};

  Chromium chromium;
  profile_ = fs::temp_directory_path() / ("manifold-mission-browser-" + std::to_string(::getpid()));
  const Status launched = chromium.Launch(*binary_, profile_.string(), kWidth, kHeight);
  ASSERT_TRUE(launched.ok()) << launched.error().Message() << chromium.Log();
  ASSERT_TRUE(chromium.Navigate(view.server().operator_url() + "&select=Robot1").ok());
  ASSERT_TRUE(
      chromium.WaitFor("window.manifold !== undefined && manifold.mapDrawn && "
                       "manifold.robotsDrawn === 2 && manifold.scanDrawn && "
                       "manifold.view.clock_s > 12",
                       40s))
      << chromium.Log();

  // A screenshot with no new view between reading the robots' places and after it. The views
  // come at 2 Hz and a screenshot can take longer on a loaded machine (the full suite on 2 cores
  // made ten tries fail): the page's messages are held (kept, and given to it afterwards) while
  // it is read and photographed.
  cv::Mat shot;
  std::vector<double> on_screen;
  ASSERT_TRUE(chromium.Evaluate(kHoldMessages).ok());
  for (int attempt = 0; attempt < 10 && on_screen.empty(); ++attempt) {
    std::this_thread::sleep_for(200ms);  // a frame asked for before the hold is drawn
    auto before = chromium.Evaluate(kRobotsOnScreen);
    shot = Screenshot(chromium, "mission-live");
    auto after = chromium.Evaluate(kRobotsOnScreen);
    ASSERT_TRUE(before.ok() && after.ok() && before->array() && after->array());
    std::vector<double> a, b;
    for (const auto& v : *before->array()) a.push_back(v.number() ? *v.number() : -1);
    for (const auto& v : *after->array()) b.push_back(v.number() ? *v.number() : -1);
    if (a == b && a.size() == 6) on_screen.assign(a.begin() + 2, a.end());
  }
  ASSERT_TRUE(chromium.Evaluate(kReleaseMessages).ok());
  ASSERT_EQ(on_screen.size(), 4u) << "the page never held still for a screenshot";
  ASSERT_EQ(shot.cols, kWidth);
  ASSERT_EQ(shot.rows, kHeight);

  // The map: free floor and walls, in the map pane (left of the 380 px side panel, below the bar).
  const cv::Mat pane = shot(cv::Rect(0, 40, kWidth - 390, kHeight - 40));
  const double area = static_cast<double>(pane.total());
  const double free = cv::countNonZero(Mask(pane, kFreeBgr, 0)) / area;
  const double walls = cv::countNonZero(Mask(pane, kWallBgr, 1)) / area;
  std::printf("map pane: %.1f%% free floor, %.2f%% walls\n", 100 * free, 100 * walls);
  EXPECT_GT(free, 0.10);
  EXPECT_GT(walls, 0.002);
  // Each robot's marker, in its colour, where its pose says.
  for (int i = 0; i < 2; ++i) {
    const cv::Point2d at(on_screen[2 * i], on_screen[2 * i + 1]);
    const cv::Rect around(static_cast<int>(at.x) - 25, static_cast<int>(at.y) - 25, 50, 50);
    ASSERT_TRUE((around & cv::Rect(0, 0, kWidth, kHeight)) == around) << "robot " << i + 1;
    const int near = cv::countNonZero(Mask(shot(around), kRobotBgr[i], 2));
    const int anywhere = cv::countNonZero(Mask(pane, kRobotBgr[i], 2));
    std::printf("Robot%d marker at (%.0f, %.0f): %d pixels of its colour around, %d in the pane\n",
                i + 1, at.x, at.y, near, anywhere);
    EXPECT_GT(near, 250) << "robot " << i + 1;  // ~390 seen; a trail through the box gives less
  }
  // The selected robot's scan: red points.
  EXPECT_GT(cv::countNonZero(Mask(pane, kScanBgr, 2)), 100);

  // The operator pauses the selected robot with the page's button...
  auto click = [&](const char* id) {
    auto r = chromium.Evaluate(std::string("(() => { const r = document.getElementById('") + id +
                               "').getBoundingClientRect(); return [r.x + r.width / 2, "
                               "r.y + r.height / 2]; })()");
    ASSERT_TRUE(r.ok() && r->array() && r->array()->size() == 2);
    ASSERT_TRUE(chromium.Click(*(*r->array())[0].number(), *(*r->array())[1].number()).ok());
  };
  click("pause");
  EXPECT_TRUE(chromium.WaitFor("manifold.view.robots[0].state === 'paused'", 10s));
  Screenshot(chromium, "mission-paused");
  // ... and ends the mission (the page asks first; the dialog is accepted).
  click("end");
  EXPECT_TRUE(chromium.WaitFor("manifold.view.ended === true", 60s));
  mission.join();
  Screenshot(chromium, "mission-ended");
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_EQ(result->stop_reason, "ended by the operator");
  ASSERT_EQ(chromium.dialogs().size(), 1u);

  EXPECT_TRUE(chromium.page_errors().empty())
      << chromium.page_errors().size() << " errors, first: " << chromium.page_errors()[0];
  EXPECT_TRUE(view.server().page_errors().empty());
  auto own = chromium.Evaluate("manifold.errors.length");
  ASSERT_TRUE(own.ok() && own->number() != nullptr);
  EXPECT_NEAR(*own->number(), 0, 1e-9);
  view.Stop();
}

}  // namespace
}  // namespace manifold::station
