// The web server over real loopback sockets, fed by a fake station (a scripted View sequence
// and a recording action sink), watched by the tests' own WebSocket client. Every wait has a
// timeout; servers listen on ephemeral ports.
#include "web/server.h"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <functional>
#include <thread>

#include "fake_station.h"
#include "web/assets.h"
#include "web/json_reader.h"
#include "ws_client.h"

namespace manifold::web {
namespace {

using namespace std::chrono_literals;
using testing::RecordingSink;
using testing::WsClient;
using testing::WsMessage;

ServerOptions TestOptions() {
  ServerOptions o;
  o.port = 0;
  o.port_fallback = false;
  o.token = "s3cret";
  return o;
}

// Waits until `condition` holds (polling), at most `timeout`.
bool Eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 5s) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return condition();
}

struct Text {
  std::string type;
  JsonValue json;
};

// The next text message (binary ones are skipped, or returned in *binary), parsed.
std::optional<Text> NextText(WsClient& client, std::chrono::milliseconds timeout = 3s,
                             std::vector<std::string>* binary = nullptr) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    auto m = client.Read(std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now()));
    if (!m) return std::nullopt;
    if (m->binary) {
      if (binary != nullptr) binary->push_back(m->data);
      continue;
    }
    auto json = ParseJson(m->data);
    EXPECT_TRUE(json.ok()) << m->data;
    if (!json.ok()) return std::nullopt;
    const JsonValue* type = json->Find("type");
    return Text{type && type->string() ? *type->string() : "", std::move(*json)};
  }
  return std::nullopt;
}

// The next text message of `type`.
std::optional<Text> NextOfType(WsClient& client, const std::string& type,
                               std::chrono::milliseconds timeout = 3s,
                               std::vector<std::string>* binary = nullptr) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    auto t = NextText(client,
                      std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now()),
                      binary);
    if (!t) return std::nullopt;
    if (t->type == type) return t;
  }
  return std::nullopt;
}

double Num(const JsonValue& v, const char* key) {
  const JsonValue* f = v.Find(key);
  return f && f->number() ? *f->number() : NAN;
}

class WebServerTest : public ::testing::Test {
 protected:
  void Start(ServerOptions options = TestOptions()) {
    server_ = std::make_unique<Server>(std::move(options), sink_.sink());
    const Status started = server_->Start();
    ASSERT_TRUE(started.ok()) << started.error().Message();
    port_ = server_->port();
  }
  void Publish(int step, int robots = 3, std::uint64_t map_revision = 1) {
    testing::ScriptOptions script;
    script.robots = robots;
    if (!map_ || map_->revision != map_revision) map_ = testing::RoomMap(map_revision);
    server_->Publish(testing::ScriptedView(step, script, map_));
  }
  // Connects a viewer and reads its hello.
  bool Join(WsClient& client, const std::string& target = "/ws") {
    if (!client.Connect(port_, target)) return false;
    auto hello = NextText(client);
    return hello && hello->type == "hello";
  }

  RecordingSink sink_;
  std::unique_ptr<Server> server_;
  std::shared_ptr<const MapImage> map_;
  std::uint16_t port_ = 0;
};

TEST_F(WebServerTest, ServesTheEmbeddedPageAndNothingElse) {
  Start();
  const auto page = WsClient::Get(port_, "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.headers.at("content-type"), "text/html; charset=utf-8");
  EXPECT_EQ(page.body, FindAsset("/index.html")->body);
  EXPECT_NE(page.headers.at("content-security-policy").find("default-src 'none'"),
            std::string::npos);
  const auto script = WsClient::Get(port_, "/app.js?v=1");
  EXPECT_EQ(script.status, 200);
  EXPECT_EQ(script.body, FindAsset("/app.js")->body);
  for (const char* path : {"/nope", "/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt",
                           "/src/web/page/app.js", "//etc/passwd"}) {
    EXPECT_EQ(WsClient::Get(port_, path).status, 404) << path;
  }
  EXPECT_EQ(WsClient::Get(port_, "/ws").status, 426);  // a socket, not a page
  const auto post =
      WsClient::Request(port_, "POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 2\r\n\r\nhi");
  EXPECT_EQ(post.status, 405);
  // A loopback server answers only requests naming a loopback host (DNS rebinding).
  EXPECT_EQ(WsClient::Get(port_, "/", {"Host: attacker.example:8080"}).status, 403);
  EXPECT_EQ(WsClient::Get(port_, "/", {"Host: localhost:1234"}).status, 200);
}

TEST_F(WebServerTest, ViewsArriveInOrderAndTheNewestAlwaysArrives) {
  Start();
  WsClient viewer;
  ASSERT_TRUE(Join(viewer));
  // One at a time: every view arrives, in order.
  for (int step = 1; step <= 5; ++step) {
    Publish(step);
    auto view = NextOfType(viewer, "view");
    ASSERT_TRUE(view.has_value()) << "step " << step;
    EXPECT_NEAR(Num(view->json, "seq"), step, 1e-9);
    EXPECT_NEAR(Num(view->json, "clock_s"), 0.5 * step, 0.051);
  }
  // A burst: views may be skipped (snapshots), never reordered, and the last one arrives.
  for (int step = 6; step <= 60; ++step) Publish(step);
  double last_seq = 5, last_clock = 2.5;
  while (last_clock < 30.0 - 1e-6) {
    auto view = NextOfType(viewer, "view");
    ASSERT_TRUE(view.has_value()) << "after clock " << last_clock;
    EXPECT_GT(Num(view->json, "seq"), last_seq);
    EXPECT_GT(Num(view->json, "clock_s"), last_clock);
    last_seq = Num(view->json, "seq");
    last_clock = Num(view->json, "clock_s");
  }
  EXPECT_NEAR(last_clock, 30.0, 0.051);
  const ServerStats stats = server_->stats();
  EXPECT_EQ(stats.views_published, 60u);
  EXPECT_LE(stats.views_encoded, 60u);
  EXPECT_GE(stats.views_encoded, 6u);
}

TEST_F(WebServerTest, TheMapIsSentOnlyWhenItChangesAndBeforeTheViewThatNeedsIt) {
  Start();
  WsClient viewer;
  ASSERT_TRUE(Join(viewer));
  std::vector<std::string> maps;
  for (int step = 1; step <= 3; ++step) {
    Publish(step, 3, /*map_revision=*/1);
    auto view = NextOfType(viewer, "view", 3s, &maps);
    ASSERT_TRUE(view.has_value());
    EXPECT_EQ(maps.size(), 1u) << "step " << step;  // the map came first, once
  }
  Publish(4, 3, /*map_revision=*/2);
  ASSERT_TRUE(NextOfType(viewer, "view", 3s, &maps).has_value());
  ASSERT_EQ(maps.size(), 2u);
  // The map message: its header, then a PNG.
  const std::string& map = maps.back();
  ASSERT_GT(map.size(), 4u);
  const std::uint32_t length =
      static_cast<unsigned char>(map[0]) | static_cast<unsigned char>(map[1]) << 8 |
      static_cast<unsigned char>(map[2]) << 16 | static_cast<unsigned char>(map[3]) << 24;
  auto header = ParseJson(std::string_view(map).substr(4, length));
  ASSERT_TRUE(header.ok());
  EXPECT_NEAR(Num(*header, "revision"), 2, 1e-9);
  EXPECT_NEAR(Num(*header, "width"), map_->width, 1e-9);
  EXPECT_EQ(map.substr(4 + length, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // A late viewer gets the current map and view at once.
  WsClient late;
  ASSERT_TRUE(Join(late));
  std::vector<std::string> late_maps;
  auto view = NextOfType(late, "view", 3s, &late_maps);
  ASSERT_TRUE(view.has_value());
  EXPECT_NEAR(Num(view->json, "seq"), 4, 1e-9);
  EXPECT_EQ(late_maps.size(), 1u);
}

TEST_F(WebServerTest, ScansGoOnlyToViewersThatSelectedTheRobot) {
  Start();
  WsClient watcher, other;
  ASSERT_TRUE(Join(watcher));
  ASSERT_TRUE(Join(other));
  Publish(1);
  ASSERT_TRUE(NextOfType(watcher, "view").has_value());
  ASSERT_TRUE(watcher.SendText(R"({"type":"select","robot":"Robot2"})"));
  auto scan = NextOfType(watcher, "scan");
  ASSERT_TRUE(scan.has_value());  // at once, from the current view
  EXPECT_EQ(*scan->json.Find("robot")->string(), "Robot2");
  EXPECT_GT(scan->json.Find("points")->array()->size(), 100u);
  Publish(2);
  scan = NextOfType(watcher, "scan");
  ASSERT_TRUE(scan.has_value());
  EXPECT_NEAR(Num(scan->json, "seq"), 2, 1e-9);
  // The other viewer got views and no scan.
  for (int i = 0; i < 2; ++i) {
    auto t = NextText(other, 1s);
    ASSERT_TRUE(t.has_value());
    EXPECT_EQ(t->type, "view");
  }
  EXPECT_FALSE(NextText(other, 200ms).has_value());
}

TEST_F(WebServerTest, ActionsReachTheSinkOnlyWithTheToken) {
  Start();
  WsClient viewer;
  ASSERT_TRUE(Join(viewer));  // anonymous: view only on a loopback bind
  Publish(1);
  ASSERT_TRUE(NextOfType(viewer, "view").has_value());
  auto reply = [&](const std::string& message) {
    EXPECT_TRUE(viewer.SendText(message));
    return NextOfType(viewer, "reply");
  };
  auto ok = reply(
      R"({"type":"action","id":1,"token":"s3cret","action":"goto","robot":"Robot1","x":3.5,"y":2})");
  ASSERT_TRUE(ok.has_value());
  EXPECT_TRUE(*ok->json.Find("ok")->bool_value());
  EXPECT_NEAR(Num(ok->json, "id"), 1, 1e-9);
  for (const char* refused :
       {R"({"type":"action","id":2,"action":"pause","robot":"Robot1"})",
        R"({"type":"action","id":3,"token":"wrong","action":"end_mission"})",
        R"({"type":"action","id":4,"token":"s3cre","action":"export"})",
        R"({"type":"action","id":5,"token":"s3cret","action":"pause","robot":"Robot9"})",
        R"({"type":"action","id":6,"token":"s3cret","action":"goto","robot":"Robot1","x":1})",
        R"({"type":"action","id":7,"token":"s3cret","action":"export","robot":"Robot1"})"}) {
    auto r = reply(refused);
    ASSERT_TRUE(r.has_value()) << refused;
    EXPECT_FALSE(*r->json.Find("ok")->bool_value()) << refused;
    EXPECT_GE(Num(r->json, "id"), 2) << refused;  // echoed, also for a malformed action
  }
  auto pause =
      reply(R"({"type":"action","id":8,"token":"s3cret","action":"pause","robot":"Robot3"})");
  ASSERT_TRUE(pause.has_value());
  EXPECT_TRUE(*pause->json.Find("ok")->bool_value());
  // The station's own refusal reaches the operator.
  sink_.set_answer(Error{"robot is lost", "drop_tag"});
  auto drop =
      reply(R"({"type":"action","id":9,"token":"s3cret","action":"drop_tag","robot":"Robot2"})");
  ASSERT_TRUE(drop.has_value());
  EXPECT_FALSE(*drop->json.Find("ok")->bool_value());
  EXPECT_EQ(*drop->json.Find("error")->string(), "drop_tag: robot is lost");

  const auto actions = sink_.actions();
  ASSERT_EQ(actions.size(), 3u);
  EXPECT_EQ(actions[0].kind, ActionKind::kGoTo);
  EXPECT_EQ(actions[0].robot, "Robot1");
  EXPECT_NEAR(actions[0].target_world.x, 3.5, 1e-12);
  EXPECT_NEAR(actions[0].target_world.y, 2.0, 1e-12);
  EXPECT_EQ(actions[1].kind, ActionKind::kPause);
  EXPECT_EQ(actions[1].robot, "Robot3");
  EXPECT_EQ(actions[2].kind, ActionKind::kDropTag);
  EXPECT_EQ(server_->stats().actions_accepted, 2u);
  EXPECT_EQ(server_->stats().actions_refused, 6u);
  EXPECT_EQ(server_->stats().bad_messages, 1u);  // the goto without y
}

TEST_F(WebServerTest, ATokenIsGeneratedWhenNoneIsGiven) {
  ServerOptions options = TestOptions();
  options.token.clear();
  Start(options);
  EXPECT_EQ(server_->token().size(), 32u);
  EXPECT_EQ(server_->url(), "http://127.0.0.1:" + std::to_string(port_) + "/");
  EXPECT_EQ(server_->operator_url(), server_->url() + "?token=" + server_->token());
  WsClient viewer;
  ASSERT_TRUE(viewer.Connect(port_, "/ws?token=" + server_->token()));
  auto hello = NextText(viewer);
  ASSERT_TRUE(hello.has_value());
  EXPECT_TRUE(*hello->json.Find("authorized")->bool_value());
}

TEST_F(WebServerTest, ANonLoopbackBindNeedsTheTokenEvenToWatch) {
  ServerOptions options = TestOptions();
  options.bind_address = "0.0.0.0";  // the test still talks to 127.0.0.1 only
  Start(options);
  WsClient anonymous;
  EXPECT_FALSE(anonymous.Connect(port_, "/ws"));
  EXPECT_EQ(anonymous.handshake().status, 401);
  WsClient wrong;
  EXPECT_FALSE(wrong.Connect(port_, "/ws?token=s3cre"));
  EXPECT_EQ(wrong.handshake().status, 401);
  WsClient operator_viewer;
  ASSERT_TRUE(operator_viewer.Connect(port_, "/ws?token=s3cret"));
  auto hello = NextText(operator_viewer);
  ASSERT_TRUE(hello.has_value());
  EXPECT_TRUE(*hello->json.Find("authorized")->bool_value());
  EXPECT_EQ(server_->stats().viewers_refused, 2u);
}

TEST_F(WebServerTest, AForeignOriginIsRefused) {
  Start();
  WsClient foreign;
  EXPECT_FALSE(foreign.Connect(port_, "/ws", {"Origin: http://evil.example"}));
  EXPECT_EQ(foreign.handshake().status, 403);
  WsClient own;
  EXPECT_TRUE(own.Connect(port_, "/ws", {"Origin: http://127.0.0.1:" + std::to_string(port_)}));
}

TEST_F(WebServerTest, AStalledViewerIsDroppedAndTheOthersGoOn) {
  ServerOptions options = TestOptions();
  options.write_stall_timeout_s = 0.3;
  options.socket_send_buffer_bytes = 4096;
  Start(options);
  WsClient stalled, reader;
  ASSERT_TRUE(stalled.Connect(port_, "/ws", {}, /*receive_buffer_bytes=*/4096));
  ASSERT_TRUE(Join(reader));
  ASSERT_TRUE(Eventually([&] { return server_->stats().viewers == 2; }));
  // Big views (32 robots, 400-point trails: ~200 kB each) until the stalled one is cut off.
  testing::ScriptOptions script;
  script.robots = 32;
  script.trail_points = 400;
  const auto map = testing::RoomMap(1);
  int step = 0;
  const bool dropped = Eventually(
      [&] {
        server_->Publish(testing::ScriptedView(++step, script, map));
        // The reader keeps reading, so it never stalls.
        while (reader.Read(10ms)) {
        }
        return server_->stats().viewers_dropped >= 1;
      },
      10s);
  ASSERT_TRUE(dropped);
  EXPECT_EQ(server_->stats().viewers_dropped, 1u);
  EXPECT_EQ(server_->stats().viewers, 1u);
  // The reader still gets the newest view.
  server_->Publish(testing::ScriptedView(1000, script, map));
  bool newest = false;
  for (int i = 0; i < 50 && !newest; ++i) {
    auto view = NextOfType(reader, "view");
    ASSERT_TRUE(view.has_value());
    newest = std::fabs(Num(view->json, "clock_s") - 500.0) < 0.051;
  }
  EXPECT_TRUE(newest);
  EXPECT_TRUE(stalled.WaitForClose(2s));
}

TEST_F(WebServerTest, TheViewerCapHolds) {
  ServerOptions options = TestOptions();
  options.max_viewers = 2;
  Start(options);
  WsClient a, b, c;
  ASSERT_TRUE(Join(a));
  ASSERT_TRUE(Join(b));
  EXPECT_FALSE(c.Connect(port_));
  EXPECT_EQ(c.handshake().status, 503);
  a.Close();
  ASSERT_TRUE(Eventually([&] { return server_->stats().viewers == 1; }));
  WsClient d;
  EXPECT_TRUE(Join(d));
}

TEST_F(WebServerTest, TheConnectionCapHolds) {
  ServerOptions options = TestOptions();
  options.max_connections = 3;
  Start(options);
  WsClient idle[3];
  for (auto& c : idle) ASSERT_TRUE(c.ConnectTcp(port_));
  // The fourth is closed at once, before it can send anything.
  WsClient extra;
  ASSERT_TRUE(extra.ConnectTcp(port_));
  EXPECT_TRUE(extra.WaitForClose(2s));
  EXPECT_TRUE(Eventually([&] { return server_->stats().connections_refused == 1; }));
  idle[0].Close();
  EXPECT_TRUE(Eventually([&] { return WsClient::Get(port_, "/").status == 200; }));
}

TEST_F(WebServerTest, OversizeRequestsAreRefused) {
  Start();
  // A header beyond 8 kB.
  const auto big_header = WsClient::Get(port_, "/", {"X-Filler: " + std::string(10000, 'a')});
  EXPECT_EQ(big_header.status, 431);
  // A body beyond 1 kB.
  const auto big_body = WsClient::Request(
      port_, "POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 5000\r\n\r\n" +
                 std::string(5000, 'b'));
  EXPECT_EQ(big_body.status, 413);
  // A WebSocket message beyond 4 kB closes the viewer with 1009 (message too big).
  WsClient viewer;
  ASSERT_TRUE(Join(viewer));
  ASSERT_TRUE(viewer.SendText(std::string(5000, ' ')));
  EXPECT_TRUE(viewer.WaitForClose(3s));
  EXPECT_EQ(viewer.close_code(), 1009);
  EXPECT_TRUE(Eventually([&] { return server_->stats().viewers == 0; }));
  // Also when it comes in fragments that only add up beyond the limit.
  WsClient fragments;
  ASSERT_TRUE(Join(fragments));
  ASSERT_TRUE(fragments.SendFrame(0x1, std::string(3000, ' '), false));
  ASSERT_TRUE(fragments.SendFrame(0x0, std::string(3000, ' '), true));
  EXPECT_TRUE(fragments.WaitForClose(3s));
  EXPECT_EQ(fragments.close_code(), 1009);
}

TEST_F(WebServerTest, BadMessagesGetAnErrorReplyAndTheViewerStays) {
  Start();
  WsClient viewer;
  ASSERT_TRUE(Join(viewer));
  ASSERT_TRUE(viewer.SendText("{not json"));
  auto reply = NextOfType(viewer, "reply");
  ASSERT_TRUE(reply.has_value());
  EXPECT_FALSE(*reply->json.Find("ok")->bool_value());
  Publish(1);
  EXPECT_TRUE(NextOfType(viewer, "view").has_value());
}

TEST_F(WebServerTest, PageErrorsAreKept) {
  ServerOptions options = TestOptions();
  options.max_page_errors = 3;
  Start(options);
  WsClient viewer;
  ASSERT_TRUE(Join(viewer));
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(viewer.SendText(R"({"type":"page_error","message":"TypeError )" +
                                std::to_string(i) + "\"}"));
  }
  ASSERT_TRUE(Eventually([&] { return server_->stats().page_errors == 5; }));
  EXPECT_EQ(server_->page_errors(),
            (std::vector<std::string>{"TypeError 2", "TypeError 3", "TypeError 4"}));
}

TEST_F(WebServerTest, ATakenPortFallsBackToAFreeOne) {
  // Hold a port, as another program would.
  const int holder = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(holder, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(holder, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(holder, 1), 0);
  socklen_t length = sizeof address;
  ::getsockname(holder, reinterpret_cast<sockaddr*>(&address), &length);
  const std::uint16_t taken = ntohs(address.sin_port);

  ServerOptions strict = TestOptions();
  strict.port = taken;
  Server refused(strict, {});
  const Status failed = refused.Start();
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().Message().find(std::to_string(taken)), std::string::npos);

  ServerOptions fallback = strict;
  fallback.port_fallback = true;
  Server server(fallback, {});
  ASSERT_TRUE(server.Start().ok());
  EXPECT_NE(server.port(), taken);
  EXPECT_NE(server.url().find(":" + std::to_string(server.port()) + "/"), std::string::npos);
  EXPECT_EQ(WsClient::Get(server.port(), "/").status, 200);
  ::close(holder);
}

TEST_F(WebServerTest, BindsLocalhostAndRefusesANameItCannotBind) {
  ServerOptions local = TestOptions();
  local.bind_address = "localhost";
  Start(local);
  EXPECT_EQ(WsClient::Get(port_, "/").status, 200);
  EXPECT_EQ(server_->url(), "http://localhost:" + std::to_string(port_) + "/");
  ServerOptions bad = TestOptions();
  bad.bind_address = "no.such.host";
  Server server(bad, {});
  const Status failed = server.Start();
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().Message().find("no.such.host"), std::string::npos);
}

TEST_F(WebServerTest, StopClosesTheViewersAndPublishingAfterwardsIsHarmless) {
  Start();
  WsClient viewer;
  ASSERT_TRUE(Join(viewer));
  Publish(1);
  server_->Stop();
  EXPECT_TRUE(viewer.WaitForClose(3s));
  Publish(2);       // no one listens; nothing breaks
  server_->Stop();  // idempotent
}

}  // namespace
}  // namespace manifold::web
