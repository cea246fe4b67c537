// The page in a real browser: headless Chromium (Debian's chromium) loads it from the web
// server fed by the fake station, and the tests judge the screenshot's pixels (the map's walls
// where the room is, each robot's marker where its pose says, the selected robot's scan around
// it), click on the map and the buttons (the actions reach the station's sink), and restart the
// server under the page (it reconnects). The page's own error log and the browser's console
// must stay empty. Skipped, saying why, where Chromium is absent.
// MANIFOLD_WEB_SCREENSHOTS=DIR keeps the screenshots there, to look at.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "chromium.h"
#include "fake_station.h"
#include "web/server.h"

namespace manifold::web {
namespace {

using namespace std::chrono_literals;
using testing::Chromium;
using testing::RecordingSink;

constexpr int kWidth = 1280, kHeight = 800;
constexpr int kStep = 10;  // the scripted view shown: poses are fixed
constexpr double kRoomWidthM = 12.0, kRoomHeightM = 8.0;
// The page's colours (app.js ROBOT_COLOURS, the scan) and the map's wall colour (png.h).
const cv::Vec3b kRobotBgr[] = {{180, 119, 31}, {46, 87, 228}, {44, 160, 44}};
const cv::Vec3b kScanBgr{31, 59, 255};

// The web server with a publisher thread showing one scripted view over and over.
class Station {
 public:
  Station(std::uint16_t port, std::string title) {
    ServerOptions options;
    options.port = port;
    options.port_fallback = false;
    options.token = "browser-token";
    server_ = std::make_unique<Server>(options, sink_.sink());
    status_ = server_->Start();
    map_ = testing::RoomMap(1, kRoomWidthM, kRoomHeightM);
    publisher_ = std::thread([this, title] {
      while (!stop_) {
        View view = testing::ScriptedView(kStep, script_, map_);
        view.title = title;
        server_->Publish(std::move(view));
        std::this_thread::sleep_for(100ms);
      }
    });
  }
  ~Station() {
    stop_ = true;
    publisher_.join();
    server_->Stop();
  }
  const Status& status() const { return status_; }
  Server& server() { return *server_; }
  RecordingSink& sink() { return sink_; }
  const testing::ScriptOptions& script() const { return script_; }

 private:
  RecordingSink sink_;
  std::unique_ptr<Server> server_;
  Status status_ = OkStatus();
  std::shared_ptr<const MapImage> map_;
  testing::ScriptOptions script_;
  std::atomic<bool> stop_{false};
  std::thread publisher_;
};

// World <-> screenshot pixels, found from the room's outer walls in the picture: the wall cells
// span [0, W + 0.05] x [0, H + 0.05] m (fake_station.h's room, 0.05 m cells).
struct RoomInPicture {
  double left = 0, right = 0, top = 0, bottom = 0;  // pixel edges
  cv::Point2d ToPixel(double x, double y) const {
    return {left + x / (kRoomWidthM + 0.05) * (right - left),
            bottom - y / (kRoomHeightM + 0.05) * (bottom - top)};
  }
  geometry::Point2 ToWorld(cv::Point2d p) const {
    return {(p.x - left) / (right - left) * (kRoomWidthM + 0.05),
            (bottom - p.y) / (bottom - top) * (kRoomHeightM + 0.05)};
  }
};

cv::Mat Mask(const cv::Mat& bgr, cv::Vec3b colour, int tolerance) {
  cv::Mat mask;
  const cv::Scalar lo(std::max(0, colour[0] - tolerance), std::max(0, colour[1] - tolerance),
                      std::max(0, colour[2] - tolerance));
  const cv::Scalar hi(std::min(255, colour[0] + tolerance), std::min(255, colour[1] + tolerance),
                      std::min(255, colour[2] + tolerance));
  cv::inRange(bgr, lo, hi, mask);
  return mask;
}

// The map pane: left of the side panel (380 px), below the bar.
cv::Mat MapPane(const cv::Mat& shot) { return shot(cv::Rect(0, 40, kWidth - 390, kHeight - 40)); }

// Rows and columns with a long run of wall pixels are the outer walls.
std::optional<RoomInPicture> FindRoom(const cv::Mat& pane) {
  const cv::Mat walls = Mask(pane, {48, 36, 31}, 1);
  cv::Mat columns, rows;
  cv::reduce(walls / 255, columns, 0, cv::REDUCE_SUM, CV_32S);
  cv::reduce(walls / 255, rows, 1, cv::REDUCE_SUM, CV_32S);
  RoomInPicture room{1e9, -1e9, 1e9, -1e9};
  for (int x = 0; x < columns.cols; ++x) {
    if (columns.at<int>(0, x) < 100) continue;
    room.left = std::min(room.left, double(x));
    room.right = std::max(room.right, double(x + 1));
  }
  for (int y = 0; y < rows.rows; ++y) {
    if (rows.at<int>(y, 0) < 100) continue;
    room.top = std::min(room.top, double(y));
    room.bottom = std::max(room.bottom, double(y + 1));
  }
  if (room.right <= room.left || room.bottom <= room.top) return std::nullopt;
  return room;
}

class BrowserTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // OpenCV's own worker threads (TBB) are not instrumented: ThreadSanitizer would report
    // their allocations; the pictures are small enough for one thread.
    cv::setNumThreads(0);
    binary_ = testing::FindChromium();
    if (!binary_) return;
    profile_ = std::filesystem::temp_directory_path() /
               ("manifold-web-browser-" + std::to_string(::getpid()));
    chromium_ = new Chromium();
    launched_ = new Status(chromium_->Launch(*binary_, profile_.string(), kWidth, kHeight));
  }
  static void TearDownTestSuite() {
    delete chromium_;
    delete launched_;
    chromium_ = nullptr;
    launched_ = nullptr;
    if (!profile_.empty()) std::filesystem::remove_all(profile_);
  }
  void SetUp() override {
    if (!binary_) {
      GTEST_SKIP() << "no Chromium at /usr/bin/chromium (Debian package chromium, installed by "
                      "scripts/setup.sh; or set MANIFOLD_CHROMIUM)";
    }
    ASSERT_TRUE(launched_->ok()) << launched_->error().Message();
    station_ = std::make_unique<Station>(0, "first");
    ASSERT_TRUE(station_->status().ok()) << station_->status().error().Message();
  }

  // Loads the page and waits until it has drawn the map and the three robots.
  void Load(const std::string& url) {
    ASSERT_TRUE(chromium_->Navigate(url).ok());
    ASSERT_TRUE(chromium_->WaitFor(
        "window.manifold !== undefined && manifold.mapDrawn && manifold.robotsDrawn === 3", 20s))
        << chromium_->Log();
  }

  // The screenshot with the legend painted over (its symbols use the colours the test
  // looks for), and cut to the map pane.
  cv::Mat MapPaneWithoutLegend(const cv::Mat& shot) {
    cv::Mat copy = shot.clone();
    auto rect = chromium_->Evaluate(
        "(() => { const r = document.getElementById('legend').getBoundingClientRect(); "
        "return [r.x, r.y, r.width, r.height]; })()");
    EXPECT_TRUE(rect.ok() && rect->array() != nullptr && rect->array()->size() == 4);
    if (rect.ok() && rect->array() != nullptr && rect->array()->size() == 4) {
      const auto& a = *rect->array();
      cv::rectangle(copy,
                    cv::Rect(int(*a[0].number()) - 2, int(*a[1].number()) - 2,
                             int(*a[2].number()) + 4, int(*a[3].number()) + 4),
                    cv::Scalar(128, 128, 128), cv::FILLED);
    }
    return MapPane(copy).clone();
  }

  cv::Mat Screenshot(const std::string& name) {
    auto png = chromium_->Screenshot();
    EXPECT_TRUE(png.ok());
    if (!png.ok()) return {};
    if (const char* dir = std::getenv("MANIFOLD_WEB_SCREENSHOTS"); dir != nullptr) {
      std::filesystem::create_directories(dir);
      std::ofstream(std::string(dir) + "/" + name + ".png", std::ios::binary) << *png;
    }
    return cv::imdecode(std::vector<std::uint8_t>(png->begin(), png->end()), cv::IMREAD_COLOR);
  }

  void ExpectNoPageErrors() {
    EXPECT_TRUE(chromium_->page_errors().empty())
        << chromium_->page_errors().size() << " errors, first: " << chromium_->page_errors()[0];
    EXPECT_TRUE(station_->server().page_errors().empty());
    auto own = chromium_->Evaluate("manifold.errors.length");
    ASSERT_TRUE(own.ok() && own->number() != nullptr);
    EXPECT_NEAR(*own->number(), 0, 1e-9);
  }

  static std::optional<std::string> binary_;
  static std::filesystem::path profile_;
  static Chromium* chromium_;
  static Status* launched_;
  std::unique_ptr<Station> station_;
};

std::optional<std::string> BrowserTest::binary_;
std::filesystem::path BrowserTest::profile_;
Chromium* BrowserTest::chromium_ = nullptr;
Status* BrowserTest::launched_ = nullptr;

TEST_F(BrowserTest, DrawsTheMapTheRobotsAndTheSelectedRobotsScan) {
  Load(station_->server().operator_url() + "&select=Robot1");
  ASSERT_TRUE(chromium_->WaitFor("manifold.scanDrawn", 10s));
  const cv::Mat shot = Screenshot("operator-view");
  ASSERT_EQ(shot.cols, kWidth);
  ASSERT_EQ(shot.rows, kHeight);
  const cv::Mat pane = MapPaneWithoutLegend(shot);

  // The map: the room's walls frame a mostly white (free) inside with the room's proportions.
  const auto room = FindRoom(pane);
  ASSERT_TRUE(room.has_value()) << "no walls drawn";
  const double w = room->right - room->left, h = room->bottom - room->top;
  EXPECT_GT(w, 300) << "the map should fill much of the pane";
  EXPECT_NEAR(w / h, (kRoomWidthM + 0.05) / (kRoomHeightM + 0.05), 0.03);
  const cv::Mat inside = pane(cv::Rect(int(room->left), int(room->top), int(w), int(h)));
  const double free_fraction = cv::countNonZero(Mask(inside, {255, 255, 255}, 0)) / (w * h);
  EXPECT_GT(free_fraction, 0.7);

  // Each robot's marker (an arrow in its colour) is drawn at its pose.
  for (int i = 0; i < 3; ++i) {
    cv::Mat labels, stats, centroids;
    const int n =
        cv::connectedComponentsWithStats(Mask(pane, kRobotBgr[i], 2), labels, stats, centroids, 8);
    int best = 0;
    for (int k = 1; k < n; ++k) {
      if (best == 0 || stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA))
        best = k;
    }
    ASSERT_GT(best, 0) << "robot " << i + 1 << " not drawn";
    EXPECT_GT(stats.at<int>(best, cv::CC_STAT_AREA), 100) << "robot " << i + 1;
    const geometry::Point2 seen =
        room->ToWorld({centroids.at<double>(best, 0), centroids.at<double>(best, 1)});
    const geometry::SE2 truth = testing::ScriptedPose(i, kStep, station_->script());
    EXPECT_NEAR(seen.x, truth.x(), 0.15) << "robot " << i + 1;
    EXPECT_NEAR(seen.y, truth.y(), 0.15) << "robot " << i + 1;
  }

  // The selected robot's scan: red points, all around Robot1 (ranges 0.9-1.5 m from its laser).
  const cv::Mat scan = Mask(pane, kScanBgr, 2);
  EXPECT_GT(cv::countNonZero(scan), 150);
  const geometry::SE2 robot1 = testing::ScriptedPose(0, kStep, station_->script());
  std::vector<cv::Point> points;
  cv::findNonZero(scan, points);
  int far = 0;
  for (const cv::Point& p : points) {
    const geometry::Point2 world = room->ToWorld({p.x + 0.5, p.y + 0.5});
    far += (world - robot1.translation()).Norm() > 1.7;
  }
  EXPECT_EQ(far, 0);
  ExpectNoPageErrors();
}

TEST_F(BrowserTest, ClicksOnTheMapAndTheButtonsBecomeActions) {
  Load(station_->server().operator_url() + "&select=Robot2");
  const auto room = FindRoom(MapPane(Screenshot("before-click")));
  ASSERT_TRUE(room.has_value());
  // A click on free floor, away from every robot, sends the selected robot there.
  const cv::Point2d target = room->ToPixel(8.0, 2.5);
  ASSERT_TRUE(chromium_->Click(target.x, target.y + 40).ok());
  // Every button; "end mission" asks first (the dialog is accepted).
  for (const char* button : {"pause", "resume", "drop-tag", "export", "end"}) {
    auto rect =
        chromium_->Evaluate(std::string("(() => { const r = document.getElementById('") + button +
                            "').getBoundingClientRect(); return [r.x + r.width / 2, "
                            "r.y + r.height / 2]; })()");
    ASSERT_TRUE(rect.ok() && rect->array() != nullptr && rect->array()->size() == 2);
    ASSERT_TRUE(
        chromium_->Click(*(*rect->array())[0].number(), *(*rect->array())[1].number()).ok());
  }
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (station_->sink().actions().size() < 6 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  const auto actions = station_->sink().actions();
  ASSERT_EQ(actions.size(), 6u);
  EXPECT_EQ(actions[0].kind, ActionKind::kGoTo);
  EXPECT_EQ(actions[0].robot, "Robot2");
  EXPECT_NEAR(actions[0].target_world.x, 8.0, 0.1);
  EXPECT_NEAR(actions[0].target_world.y, 2.5, 0.1);
  const ActionKind kinds[] = {ActionKind::kPause, ActionKind::kResume, ActionKind::kDropTag,
                              ActionKind::kExport, ActionKind::kEndMission};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(actions[k + 1].kind, kinds[k]) << k;
    EXPECT_EQ(actions[k + 1].robot, k < 3 ? "Robot2" : "") << k;
  }
  ASSERT_EQ(chromium_->dialogs().size(), 1u);
  EXPECT_NE(chromium_->dialogs()[0].find("End the mission"), std::string::npos);
  // The page tells the operator they were done.
  EXPECT_TRUE(chromium_->WaitFor(
      "[...document.querySelectorAll('#log li')].filter(li => li.textContent.endsWith(': done'))"
      ".length === 6",
      5s));
  Screenshot("after-clicks");
  ExpectNoPageErrors();

  // Without the token the page only watches: the buttons are off and a click sends nothing.
  Load(station_->server().url() + "?select=Robot2");
  auto disabled = chromium_->Evaluate(
      "document.getElementById('pause').disabled && "
      "document.getElementById('end').disabled");
  ASSERT_TRUE(disabled.ok() && disabled->bool_value() != nullptr);
  EXPECT_TRUE(*disabled->bool_value());
  ASSERT_TRUE(chromium_->Click(target.x, target.y + 40).ok());
  EXPECT_TRUE(chromium_->WaitFor(
      "[...document.querySelectorAll('#log li')].some(li => li.textContent.includes('token'))",
      5s));
  EXPECT_EQ(station_->sink().actions().size(), 6u);
  Screenshot("view-only");
}

TEST_F(BrowserTest, ThePageReconnectsWhenTheServerComesBack) {
  Load(station_->server().operator_url());
  const std::uint16_t port = station_->server().port();
  station_.reset();  // the server goes away under the page
  ASSERT_TRUE(chromium_->WaitFor(
      "document.getElementById('link').textContent.startsWith('reconnecting')", 10s));
  station_ = std::make_unique<Station>(port, "second");
  ASSERT_TRUE(station_->status().ok()) << station_->status().error().Message();
  EXPECT_TRUE(
      chromium_->WaitFor("document.getElementById('title').textContent === 'second' && "
                         "document.getElementById('link').textContent === 'live'",
                         20s));
  EXPECT_GE(station_->server().stats().viewers_total, 1u);
  // The browser logs the refused connections itself; the page's own log stays empty.
  auto own = chromium_->Evaluate("manifold.errors.length");
  ASSERT_TRUE(own.ok() && own->number() != nullptr);
  EXPECT_NEAR(*own->number(), 0, 1e-9);
}

}  // namespace
}  // namespace manifold::web
