#include "chromium.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "web/json_writer.h"

namespace manifold::web::testing {

namespace {

using Clock = std::chrono::steady_clock;

const JsonLimits kCdpLimits{64};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Quote(const std::string& s) {
  std::string out;
  AppendJsonString(&out, s);
  return out;
}

const std::string* StringAt(const JsonValue& v, std::initializer_list<const char*> path) {
  const JsonValue* at = &v;
  for (const char* key : path) {
    at = at->Find(key);
    if (at == nullptr) return nullptr;
  }
  return at->string();
}

}  // namespace

std::optional<std::string> FindChromium() {
  if (const char* env = std::getenv("MANIFOLD_CHROMIUM"); env != nullptr && *env != '\0') {
    return std::filesystem::exists(env) ? std::optional<std::string>(env) : std::nullopt;
  }
  if (std::filesystem::exists("/usr/bin/chromium")) return "/usr/bin/chromium";
  return std::nullopt;
}

Chromium::~Chromium() {
  socket_.reset();
  if (pid_ > 0) {
    ::kill(-pid_, SIGTERM);  // its own process group: the browser and its helpers
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (pid_ > 0) {
      ::kill(-pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
}

std::string Chromium::Log() const { return ReadFile(profile_dir_ + "/chromium.log"); }

Status Chromium::Launch(const std::string& binary, const std::string& profile_dir, int width,
                        int height) {
  profile_dir_ = profile_dir;
  std::filesystem::create_directories(profile_dir);
  const std::string size = "--window-size=" + std::to_string(width) + "," + std::to_string(height);
  const std::string profile = "--user-data-dir=" + profile_dir;
  const std::string log = profile_dir + "/chromium.log";
  std::vector<std::string> args = {binary,
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--disable-quic",
                                   "--no-first-run",
                                   "--disable-background-networking",
                                   "--disable-component-update",
                                   "--disable-sync",
                                   "--disable-extensions",
                                   "--mute-audio",
                                   "--hide-scrollbars",
                                   "--remote-debugging-port=0",
                                   "--remote-debugging-address=127.0.0.1",
                                   profile,
                                   size,
                                   "about:blank"};
  pid_ = ::fork();
  if (pid_ < 0) return Error{"fork failed", binary};
  if (pid_ == 0) {
    ::setpgid(0, 0);
    // If the test process dies without its destructors (an abort, a sanitizer's halt), the
    // browser dies with it instead of living on; its helpers follow the browser.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  // Chromium writes its DevTools port into the profile: "PORT\n/devtools/browser/ID".
  const std::string active = profile_dir + "/DevToolsActivePort";
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  std::string port_text;
  while (Clock::now() < deadline) {
    port_text = ReadFile(active);
    if (port_text.find('\n') != std::string::npos) break;
    if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
      pid_ = -1;
      return Error{"chromium exited at start: " + Log(), binary};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const int port = std::atoi(port_text.c_str());
  if (port <= 0) return Error{"no DevTools port within 60 s", binary};
  // A new page, then its own socket.
  const auto created = WsClient::Request(static_cast<std::uint16_t>(port),
                                         "PUT /json/new?about:blank HTTP/1.1\r\nHost: 127.0.0.1:" +
                                             std::to_string(port) + "\r\nConnection: close\r\n\r\n",
                                         10000ms);
  auto target = ParseJson(created.body, kCdpLimits);
  const std::string* ws_url = target ? StringAt(*target, {"webSocketDebuggerUrl"}) : nullptr;
  if (created.status != 200 || ws_url == nullptr) {
    return Error{"could not open a page (HTTP " + std::to_string(created.status) + ")", binary};
  }
  const std::size_t path = ws_url->find("/devtools/");
  socket_ = std::make_unique<WsClient>();
  if (path == std::string::npos ||
      !socket_->Connect(static_cast<std::uint16_t>(port), ws_url->substr(path), {}, 0, 10000ms)) {
    return Error{"could not attach to the page", *ws_url};
  }
  for (const char* domain : {"Page.enable", "Runtime.enable", "Log.enable"}) {
    if (auto r = Call(domain); !r) return r.error();
  }
  const std::string metrics = "{\"width\":" + std::to_string(width) +
                              ",\"height\":" + std::to_string(height) +
                              ",\"deviceScaleFactor\":1,\"mobile\":false}";
  if (auto r = Call("Emulation.setDeviceMetricsOverride", metrics); !r) return r.error();
  return OkStatus();
}

Result<JsonValue> Chromium::Call(const std::string& method, const std::string& params_json,
                                 std::chrono::milliseconds timeout) {
  if (!socket_) return Error{"not attached", method};
  const int id = next_id_++;
  const std::string message = "{\"id\":" + std::to_string(id) + ",\"method\":" + Quote(method) +
                              ",\"params\":" + params_json + "}";
  if (!socket_->SendText(message)) return Error{"send failed", method};
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    auto m = socket_->Read(
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()));
    if (!m) break;
    auto json = ParseJson(m->data, kCdpLimits);
    if (!json) return Error{"bad CDP message: " + json.error().Message(), method};
    const JsonValue* reply_id = json->Find("id");
    if (reply_id == nullptr) {
      OnEvent(*json);
      continue;
    }
    if (reply_id->number() == nullptr || *reply_id->number() != id) continue;
    if (const std::string* error = StringAt(*json, {"error", "message"})) {
      return Error{*error, method};
    }
    const JsonValue* result = json->Find("result");
    return result != nullptr ? *result : JsonValue();
  }
  return Error{"no reply", method};
}

void Chromium::OnEvent(const JsonValue& message) {
  const std::string* method = StringAt(message, {"method"});
  if (method == nullptr) return;
  const JsonValue* params = message.Find("params");
  if (params == nullptr) return;
  if (*method == "Page.javascriptDialogOpening") {
    // A confirm() blocks the page (and the click that opened it) until it is answered. The
    // answer's own reply is skipped by Call() like any reply to another id.
    const std::string* text = StringAt(*params, {"message"});
    dialogs_.push_back(text ? *text : std::string());
    socket_->SendText("{\"id\":" + std::to_string(next_id_++) +
                      ",\"method\":\"Page.handleJavaScriptDialog\",\"params\":{\"accept\":true}}");
  } else if (*method == "Runtime.exceptionThrown") {
    const std::string* text = StringAt(*params, {"exceptionDetails", "exception", "description"});
    if (text == nullptr) text = StringAt(*params, {"exceptionDetails", "text"});
    page_errors_.push_back("exception: " + (text ? *text : std::string("?")));
  } else if (*method == "Runtime.consoleAPICalled") {
    const std::string* level = StringAt(*params, {"type"});
    if (level != nullptr && (*level == "error" || *level == "warning" || *level == "assert")) {
      page_errors_.push_back("console." + *level);
    }
  } else if (*method == "Log.entryAdded") {
    const std::string* level = StringAt(*params, {"entry", "level"});
    const std::string* text = StringAt(*params, {"entry", "text"});
    if (level != nullptr && (*level == "error" || *level == "warning")) {
      page_errors_.push_back("log " + *level + ": " + (text ? *text : std::string("?")));
    }
  }
}

Status Chromium::Navigate(const std::string& url) {
  auto r = Call("Page.navigate", "{\"url\":" + Quote(url) + "}");
  if (!r) return r.error();
  if (const std::string* error = StringAt(*r, {"errorText"})) return Error{*error, url};
  return OkStatus();
}

Result<JsonValue> Chromium::Evaluate(const std::string& expression) {
  auto r =
      Call("Runtime.evaluate", "{\"expression\":" + Quote(expression) + ",\"returnByValue\":true}");
  if (!r) return r.error();
  if (r->Find("exceptionDetails") != nullptr) return Error{"exception", expression};
  const JsonValue* value = r->Find("result") ? r->Find("result")->Find("value") : nullptr;
  return value != nullptr ? *value : JsonValue();
}

bool Chromium::WaitFor(const std::string& expression, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    auto v = Evaluate(expression);
    if (v && v->bool_value() != nullptr && *v->bool_value()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

Status Chromium::Click(double x, double y) {
  for (const char* type : {"mousePressed", "mouseReleased"}) {
    std::string params = "{\"type\":\"" + std::string(type) + "\",\"x\":";
    AppendJsonNumber(&params, x, 1);
    params += ",\"y\":";
    AppendJsonNumber(&params, y, 1);
    params += ",\"button\":\"left\",\"buttons\":1,\"clickCount\":1}";
    if (auto r = Call("Input.dispatchMouseEvent", params); !r) return r.error();
  }
  return OkStatus();
}

Result<std::string> Chromium::Screenshot() {
  auto r = Call("Page.captureScreenshot", "{\"format\":\"png\"}", 30000ms);
  if (!r) return r.error();
  const std::string* data = StringAt(*r, {"data"});
  if (data == nullptr) return Error{"no data", "Page.captureScreenshot"};
  auto png = Base64Decode(*data);
  if (!png) return Error{"bad base64", "Page.captureScreenshot"};
  return *png;
}

std::optional<std::string> Base64Decode(std::string_view text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  out.reserve(text.size() * 3 / 4);
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    if (c == '=') break;
    const int v = value(c);
    if (v < 0) return std::nullopt;
    bits = (bits << 6) | static_cast<std::uint32_t>(v);
    if (++count == 4) {
      out.push_back(static_cast<char>(bits >> 16));
      out.push_back(static_cast<char>((bits >> 8) & 0xFF));
      out.push_back(static_cast<char>(bits & 0xFF));
      bits = 0;
      count = 0;
    }
  }
  if (count == 1) return std::nullopt;
  if (count == 2) out.push_back(static_cast<char>(bits >> 4));
  if (count == 3) {
    out.push_back(static_cast<char>(bits >> 10));
    out.push_back(static_cast<char>((bits >> 2) & 0xFF));
  }
  return out;
}

}  // namespace manifold::web::testing
