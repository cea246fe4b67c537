// Integration tests of the simulator server over real loopback TCP on ephemeral ports.
// Every wait has a timeout; time-scale 20 keeps each test short.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "server_fixture.h"
#include "sim/truth_files.h"
#include "test_client.h"
#include "usarsim/frames.h"
#include "support/files.h"
#include "usarsim/messages.h"

namespace manifold::sim::server::testing {
namespace {

using Clock = std::chrono::steady_clock;

struct WirePose {
  double x, y, yaw, time_s;
};

// The first GroundTruth reading stamped at or after min_time_s (sim time).
std::optional<WirePose> GroundTruth(TestClient& client, double min_time_s = 0.0,
                                    std::chrono::milliseconds timeout = 2000ms) {
  const auto line = client.WaitFor(
      [min_time_s](const std::string& l) {
        return l.find("{Type GroundTruth}") != std::string::npos &&
               std::atof(Segment(l, "Time").value_or("-1").c_str()) >= min_time_s - 1e-6;
      },
      timeout);
  if (!line) return std::nullopt;
  const auto location = Vector3(Segment(*line, "Location").value_or(""));
  const auto orientation = Vector3(Segment(*line, "Orientation").value_or(""));
  if (!location || !orientation) return std::nullopt;
  return WirePose{(*location)[0], (*location)[1], (*orientation)[2],
                  std::atof(Segment(*line, "Time").value_or("0").c_str())};
}

// Connects, reads the banner and spawns `name` at `tag`; the first GroundTruth is returned.
std::optional<WirePose> Spawn(TestClient& client, std::uint16_t port, const std::string& name,
                              const std::string& tag) {
  if (!client.Connect(port)) return std::nullopt;
  if (!client.WaitForPrefix("NFO")) return std::nullopt;
  client.SendLine("INIT {ClassName USARBot.P2AT} {Name " + name + "} {Start " + tag + "}");
  return GroundTruth(client);
}

bool IsLaser(const std::string& line) {
  return line.find("{Type RangeScanner}") != std::string::npos;
}

// Laser lines received within `window`.
int CountLasers(TestClient& client, std::chrono::milliseconds window) {
  int n = 0;
  const auto end = Clock::now() + window;
  while (Clock::now() < end) {
    const auto line = client.ReadLine(std::chrono::duration_cast<std::chrono::milliseconds>(
        std::max(Clock::duration(1ms), end - Clock::now())));
    if (line && IsLaser(*line)) ++n;
    if (!line && !client.connected()) break;
  }
  return n;
}


class SimServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(TestroomPath())) GTEST_SKIP() << "no " << TestroomPath();
  }
};

TEST_F(SimServerTest, SendsBannerOnConnect) {
  RunningServer server(FastOptions());
  TestClient client;
  ASSERT_TRUE(client.Connect(server.port()));
  const auto banner = client.ReadLine();
  ASSERT_TRUE(banner);
  EXPECT_EQ(*banner,
            "NFO {Gametype BotDeathMatch} {Level " + server.world().name + "} {TimeLimit 0}");
}

TEST_F(SimServerTest, AnswersGetStartPosesInWireFrame) {
  RunningServer server(FastOptions());
  TestClient client;
  ASSERT_TRUE(client.Connect(server.port()));
  client.SendLine("GETSTARTPOSES");
  const auto line = client.WaitForPrefix("NFO {StartPoses");
  ASSERT_TRUE(line);
  const auto& starts = server.world().start_poses;
  ASSERT_FALSE(starts.empty());
  EXPECT_EQ(Segment(*line, "StartPoses"), std::to_string(starts.size()));
  // {tag x,y,z r,p,y ...}: y and yaw negated.
  const auto open = line->find("{" + starts[0].tag + " ");
  ASSERT_NE(open, std::string::npos) << *line;
  std::istringstream poses(line->substr(open + 1 + starts[0].tag.size()));
  std::string location, rotation;
  poses >> location >> rotation;
  const auto l = Vector3(location);
  const auto r = Vector3(rotation);
  ASSERT_TRUE(l && r) << *line;
  EXPECT_NEAR((*l)[0], starts[0].pose.x(), 1e-3);
  EXPECT_NEAR((*l)[1], -starts[0].pose.y(), 1e-3);
  EXPECT_NEAR(geometry::AngleDiff((*r)[2], -starts[0].pose.theta()), 0.0, 1e-3);
}

TEST_F(SimServerTest, SpawnsByStartTagAndStreamsSensors) {
  RunningServer server(FastOptions());
  const auto& start = server.world().start_poses.at(0);
  TestClient client;
  const auto truth = Spawn(client, server.port(), "R1", start.tag);
  ASSERT_TRUE(truth);
  EXPECT_NEAR(truth->x, start.pose.x(), 0.02);
  EXPECT_NEAR(truth->y, -start.pose.y(), 0.02);
  bool sta = false, laser = false, odometry = false, ins = false;
  const auto end = Clock::now() + 2s;
  while (!(sta && laser && odometry && ins) && Clock::now() < end) {
    const auto line = client.ReadLine(500ms);
    if (!line) break;
    sta |= line->starts_with("STA {Time");
    odometry |= line->find("{Type Odometry}") != std::string::npos;
    ins |= line->starts_with("SEN {Type INS}");
    if (IsLaser(*line)) {
      laser = true;
      const auto ranges = Segment(*line, "Range").value_or("");
      EXPECT_EQ(std::count(ranges.begin(), ranges.end(), ',') + 1, 181);
    }
  }
  EXPECT_TRUE(sta && laser && odometry && ins);
}

TEST_F(SimServerTest, SpawnsByLocationAndRotation) {
  RunningServer server(FastOptions());
  const auto& start = server.world().start_poses.at(0);  // a known free spot
  const auto wire = usarsim::WorldSE2ToWire(geometry::SE2(start.pose.x(), start.pose.y(), 0.5));
  TestClient client;
  ASSERT_TRUE(client.Connect(server.port()));
  std::ostringstream init;
  init << "INIT {ClassName USARBot.P3AT} {Name L1} {Location " << wire.location.x << ","
       << wire.location.y << ",0} {Rotation 0,0," << wire.orientation.z << "}";
  client.SendLine(init.str());
  const auto truth = GroundTruth(client);
  ASSERT_TRUE(truth);
  EXPECT_NEAR(truth->x, start.pose.x(), 0.02);
  EXPECT_NEAR(truth->y, -start.pose.y(), 0.02);
  EXPECT_NEAR(geometry::AngleDiff(truth->yaw, -0.5), 0.0, 0.01);
}

TEST_F(SimServerTest, DriveForwardMovesAlongHeading) {
  RunningServer server(FastOptions());
  TestClient client;
  const auto before = Spawn(client, server.port(), "R1", server.world().start_poses.at(0).tag);
  ASSERT_TRUE(before);
  client.SendLine("DRIVE {Left 2} {Right 2}");
  // The command lands a little after `before`; 1.5 sim s later at 0.26 m/s is > 0.2 m.
  const auto after = GroundTruth(client, before->time_s + 1.5);
  ASSERT_TRUE(after);
  const double dx = after->x - before->x, dy = after->y - before->y;
  const double along = dx * std::cos(before->yaw) + dy * std::sin(before->yaw);
  const double across = -dx * std::sin(before->yaw) + dy * std::cos(before->yaw);
  EXPECT_GT(along, 0.2);
  EXPECT_NEAR(across, 0.0, 0.05);
}

TEST_F(SimServerTest, LeftSlowerThanRightTurnsLeft) {
  RunningServer server(FastOptions());
  TestClient client;
  const auto before = Spawn(client, server.port(), "R1", server.world().start_poses.at(0).tag);
  ASSERT_TRUE(before);
  client.SendLine("DRIVE {Left -1} {Right 1}");
  // 0.13 * 2 / 0.4712 = 0.55 rad/s: about 0.55 rad in the next 1.2 sim s.
  const auto after = GroundTruth(client, before->time_s + 1.2);
  ASSERT_TRUE(after);
  // Turning left: world yaw grows, so wire yaw (clockwise positive) decreases.
  const double turned_wire = geometry::AngleDiff(after->yaw, before->yaw);
  EXPECT_LT(turned_wire, -0.3);
  EXPECT_GT(turned_wire, -0.8);
  EXPECT_NEAR(after->x, before->x, 0.05);  // on the spot
}

TEST_F(SimServerTest, GetConfAndGetGeoDescribeRobotAndSensors) {
  RunningServer server(FastOptions());
  TestClient client;
  ASSERT_TRUE(Spawn(client, server.port(), "R1", server.world().start_poses.at(0).tag));
  const std::pair<const char*, const char*> expected[] = {
      {"Robot", "{Type GroundVehicle}"},     {"RangeScanner", "{Type RangeScanner}"},
      {"Odometry", "{Type Odometry}"},       {"INS", "{Type INS}"},
      {"GroundTruth", "{Type GroundTruth}"}, {"RFID", "{Type RFID}"},
      {"VictRFID", "{Type VictRFID}"}};
  for (const auto& [type, marker] : expected) {
    for (const char* command : {"CONF", "GEO"}) {
      client.SendLine(std::string("GET") + command + " {Type " + type + "}");
      const auto line = client.WaitForPrefix(std::string(command) + " ");
      ASSERT_TRUE(line) << command << " " << type;
      EXPECT_NE(line->find(marker), std::string::npos) << *line;
    }
  }
  client.SendLine("GETCONF {Type RangeScanner}");
  const auto conf = client.WaitForPrefix("CONF ");
  ASSERT_TRUE(conf);
  EXPECT_EQ(Segment(*conf, "MaxRange"), "20.0000");
}

TEST_F(SimServerTest, RfidReleaserAnswersOkAndTagIsInTruth) {
  const auto dir = manifold::testing::FreshTestDir("sim_server");
  ServerOptions options = FastOptions();
  options.write_truth = [d = dir.string()](const Truth& t) { return sim::WriteTruthFiles(d, t); };
  RunningServer server(options);
  TestClient client;
  const auto pose = Spawn(client, server.port(), "R1", server.world().start_poses.at(0).tag);
  ASSERT_TRUE(pose);
  client.SendLine("SET {Type RFIDReleaser} {Name Gun} {Opcode Release}");
  const auto res = client.WaitForPrefix("RES ");
  ASSERT_TRUE(res);
  EXPECT_EQ(Segment(*res, "Status"), "OK");
  EXPECT_EQ(Segment(*res, "Type"), "RFIDReleaser");
  client.Close();
  ASSERT_TRUE(server.Stop().ok());
  const std::string csv = manifold::testing::ReadText((dir / "landmarks.csv").string());
  // Released ids start at 10000 (ReleaserOptions); the tag lies under the robot (world frame).
  const auto at = csv.find("rfid,10000,");
  ASSERT_NE(at, std::string::npos) << csv;
  double x = 0, y = 0;
  ASSERT_EQ(std::sscanf(csv.c_str() + at, "rfid,10000,%lf,%lf", &x, &y), 2);
  EXPECT_NEAR(x, pose->x, 0.1);
  EXPECT_NEAR(y, -pose->y, 0.1);
  std::filesystem::remove_all(dir);
}

TEST_F(SimServerTest, SeveralClientsEachGetTheirOwnStream) {
  RunningServer server(FastOptions());
  const auto& starts = server.world().start_poses;
  ASSERT_GE(starts.size(), 2u);
  const std::size_t n = std::min<std::size_t>(starts.size(), 3);
  std::vector<std::unique_ptr<TestClient>> clients;
  for (std::size_t i = 0; i < n; ++i) {
    clients.push_back(std::make_unique<TestClient>());
    ASSERT_TRUE(Spawn(*clients[i], server.port(), "R" + std::to_string(i), starts[i].tag));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto truth = GroundTruth(*clients[i]);
    ASSERT_TRUE(truth);
    EXPECT_NEAR(truth->x, starts[i].pose.x(), 0.05) << i;
    EXPECT_NEAR(truth->y, -starts[i].pose.y(), 0.05) << i;
  }
}

TEST_F(SimServerTest, GarbageFromOneClientDoesNotDisturbAnother) {
  RunningServer server(FastOptions());
  TestClient good, bad;
  ASSERT_TRUE(Spawn(good, server.port(), "R1", server.world().start_poses.at(0).tag));
  ASSERT_TRUE(bad.Connect(server.port()));
  std::string binary;
  for (int i = 0; i < 4096; ++i) binary.push_back(static_cast<char>((i * 37) & 0xff));
  std::thread flood([&] {
    bad.SendRaw(binary);
    bad.SendRaw("\r\nDRIVE {Left nan} {Right inf}\r\nFOO {Bar}\r\n{{{}}}\r\nINIT {ClassName\r\n");
    bad.SendRaw(std::string(1 << 20, 'x') + "\r\n");  // a 1 MB line, discarded by the framer
    bad.SendLine("DRIVE {Left 1} {Right 1}");         // no robot: ignored
  });
  good.SendLine("DRIVE {Left 1} {Right 1}");
  const int lasers = CountLasers(good, 500ms);  // 10 sim s -> 50 scans expected
  flood.join();
  EXPECT_GE(lasers, 35);
  // The garbage connection still works afterwards.
  bad.SendLine("GETSTARTPOSES");
  EXPECT_TRUE(bad.WaitForPrefix("NFO {StartPoses", 3000ms));
}

TEST_F(SimServerTest, ClientThatNeverReadsIsCutOffWhileOthersKeepTheirRate) {
  ServerOptions options = FastOptions();
  options.max_queued_bytes = 64 * 1024;
  options.socket_send_buffer_bytes = 8 * 1024;
  RunningServer server(options);
  const auto& starts = server.world().start_poses;
  ASSERT_GE(starts.size(), 2u);
  TestClient sleeper;
  ASSERT_TRUE(sleeper.Connect(server.port(), 4096));
  sleeper.SendLine("INIT {ClassName USARBot.P2AT} {Name Sleepy} {Start " + starts[1].tag + "}");
  TestClient reader;
  ASSERT_TRUE(Spawn(reader, server.port(), "R1", starts[0].tag));
  const int lasers = CountLasers(reader, 1500ms);  // 30 sim s -> 150 scans expected
  EXPECT_GE(lasers, 120);
  const auto end = Clock::now() + 2s;
  while (server.server().connection_count() > 1 && Clock::now() < end)
    std::this_thread::sleep_for(10ms);
  EXPECT_EQ(server.server().connection_count(), 1u);
  EXPECT_TRUE(sleeper.WaitForClose(2000ms));
}

TEST_F(SimServerTest, DisconnectRemovesRobotAndRespawnWorks) {
  RunningServer server(FastOptions());
  const auto tag = server.world().start_poses.at(0).tag;
  {
    TestClient first;
    ASSERT_TRUE(Spawn(first, server.port(), "R1", tag));
  }
  const auto end = Clock::now() + 2s;
  while (server.server().connection_count() > 0 && Clock::now() < end)
    std::this_thread::sleep_for(5ms);
  ASSERT_EQ(server.server().connection_count(), 0u);
  // Same name, same start: only possible when the first robot is gone.
  TestClient second;
  EXPECT_TRUE(Spawn(second, server.port(), "R1", tag));
}

TEST_F(SimServerTest, DisconnectRobotCutsOnlyThatRobotsConnection) {
  RunningServer server(FastOptions());
  const auto& starts = server.world().start_poses;
  ASSERT_GE(starts.size(), 2u);
  TestClient alpha, bravo;
  ASSERT_TRUE(Spawn(alpha, server.port(), "Alpha", starts[0].tag));
  ASSERT_TRUE(Spawn(bravo, server.port(), "Bravo", starts[1].tag));
  ASSERT_EQ(server.server().connection_count(), 2u);
  EXPECT_EQ(server.server().DisconnectRobot("Nobody"), 0u);

  EXPECT_EQ(server.server().DisconnectRobot("Alpha"), 1u);
  const double cut_s = server.server().sim_time_s();
  EXPECT_EQ(server.server().connection_count(), 1u);  // gone before DisconnectRobot returned
  EXPECT_TRUE(alpha.WaitForClose(2000ms));
  EXPECT_EQ(server.server().DisconnectRobot("Alpha"), 0u);
  // Bravo's scans keep coming: 5 sim s later (0.25 s of wall time), and at their rate.
  const auto later = bravo.WaitFor(
      [cut_s](const std::string& l) {
        return IsLaser(l) && std::atof(Segment(l, "Time").value_or("0").c_str()) > cut_s + 5.0;
      },
      3000ms);
  EXPECT_TRUE(later);
  EXPECT_GE(CountLasers(bravo, 500ms), 35);  // 10 sim s -> 50 scans expected
  EXPECT_TRUE(bravo.connected());
  // Alpha left the simulation: its name and start pose are free again.
  TestClient again;
  EXPECT_TRUE(Spawn(again, server.port(), "Alpha", starts[0].tag));
  ASSERT_TRUE(server.Stop().ok());
  EXPECT_EQ(server.server().DisconnectRobot("Bravo"), 0u);  // not serving: no wait
}

TEST_F(SimServerTest, WritesTruthFilesWhenStopped) {
  const auto dir = manifold::testing::FreshTestDir("sim_server");
  ServerOptions options = FastOptions();
  options.write_truth = [d = dir.string()](const Truth& t) { return sim::WriteTruthFiles(d, t); };
  RunningServer server(options);
  TestClient client;
  ASSERT_TRUE(Spawn(client, server.port(), "Truthy", server.world().start_poses.at(0).tag));
  const int lasers = CountLasers(client, 300ms);
  client.Close();
  ASSERT_TRUE(server.Stop().ok());
  const std::string tum = manifold::testing::ReadText((dir / "Truthy.tum").string());
  const auto poses = std::count(tum.begin(), tum.end(), '\n');
  EXPECT_GE(poses, lasers);
  EXPECT_LE(poses, lasers + 20);
  const auto& start = server.world().start_poses.at(0).pose;
  double t, x, y;
  ASSERT_EQ(std::sscanf(tum.c_str(), "%lf %lf %lf", &t, &x, &y), 3);
  EXPECT_NEAR(x, start.x(), 0.02);  // world frame
  EXPECT_NEAR(y, start.y(), 0.02);
  const std::string csv = manifold::testing::ReadText((dir / "landmarks.csv").string());
  EXPECT_TRUE(csv.starts_with("type,id,x,y\n"));
  const auto lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(static_cast<std::size_t>(lines),
            1 + server.world().rfid_tags.size() + server.world().victims.size());
  std::filesystem::remove_all(dir);
}

TEST_F(SimServerTest, StopsByItselfAfterDuration) {
  ServerOptions options = FastOptions();
  options.duration_s = 2.0;  // 0.1 s wall
  SimOptions sim_options;
  auto world = LoadTestroom(&sim_options);
  Server server(std::make_unique<SimHost>(world, sim_options, 1), options);
  ASSERT_TRUE(server.Listen().ok());
  const auto start = Clock::now();
  ASSERT_TRUE(server.Run().ok());
  EXPECT_LT(Clock::now() - start, 2s);
  EXPECT_NEAR(server.sim_time_s(), 2.0, 0.02);
}

}  // namespace
}  // namespace manifold::sim::server::testing

namespace manifold::sim::server::testing {
namespace {

// Issue 13: beyond max_connections a connection is refused; the ones inside are served.
TEST_F(SimServerTest, RefusesConnectionsBeyondTheCap) {
  ServerOptions options = FastOptions();
  options.max_connections = 2;
  RunningServer server(options);
  TestClient a, b, c;
  ASSERT_TRUE(a.Connect(server.port()));
  ASSERT_TRUE(a.WaitForPrefix("NFO"));
  ASSERT_TRUE(b.Connect(server.port()));
  ASSERT_TRUE(b.WaitForPrefix("NFO"));
  ASSERT_TRUE(c.Connect(server.port()));  // the handshake completes; then the server closes it
  EXPECT_TRUE(c.WaitForClose(2s));
  EXPECT_EQ(server.server().connection_count(), 2u);
  a.Close();
  // A place is free again.
  const auto deadline = Clock::now() + 2s;
  while (server.server().connection_count() > 1 && Clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  TestClient d;
  ASSERT_TRUE(d.Connect(server.port()));
  EXPECT_TRUE(d.WaitForPrefix("NFO"));
}

// Issue 13: a connection that never spawns a robot is dropped after idle_timeout_s; one that
// did stays.
TEST_F(SimServerTest, DropsConnectionsThatNeverInit) {
  ServerOptions options = FastOptions();
  options.idle_timeout_s = 0.4;
  RunningServer server(options);
  TestClient idle, busy;
  ASSERT_TRUE(idle.Connect(server.port()));
  ASSERT_TRUE(Spawn(busy, server.port(), "R1", server.world().start_poses.at(0).tag));
  const auto start = Clock::now();
  idle.SendLine("GETSTARTPOSES");  // talking is not spawning
  EXPECT_TRUE(idle.WaitForClose(3s));
  const double waited = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_GT(waited, 0.3);
  EXPECT_LT(waited, 1.5);
  EXPECT_TRUE(GroundTruth(busy).has_value()) << "the robot's connection stays";
}

// USARSim writes each line on its own (SendLine); with write_per_line the stream stays whole.
TEST_F(SimServerTest, OneWritePerLineKeepsEveryLine) {
  ServerOptions options = FastOptions();
  options.write_per_line = true;
  RunningServer server(options);
  TestClient client;
  ASSERT_TRUE(Spawn(client, server.port(), "R1", server.world().start_poses.at(0).tag));
  int lasers = 0, decoded = 0, lines = 0;
  const auto end = Clock::now() + 1s;
  while (Clock::now() < end) {
    const auto line = client.ReadLine(500ms);
    if (!line) break;
    ++lines;
    decoded += usarsim::Decode(*line).ok();
    lasers += IsLaser(*line);
  }
  EXPECT_GT(lasers, 10);  // 1 s wall at time-scale 20: about 100 scans
  EXPECT_EQ(decoded, lines);
}

}  // namespace
}  // namespace manifold::sim::server::testing
