// A headless Chromium for the browser tests, driven over its DevTools protocol (CDP) with the
// tests' own WebSocket client: launch with a fresh profile, open one page, navigate, evaluate
// JavaScript, click, take screenshots, and collect the page's console errors and uncaught
// exceptions. The process (its own process group) is killed by its id when this object goes.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "web/json_reader.h"
#include "ws_client.h"

namespace manifold::web::testing {

// /usr/bin/chromium (Debian's package), or MANIFOLD_CHROMIUM when set; nullopt when absent.
std::optional<std::string> FindChromium();

class Chromium {
 public:
  Chromium() = default;
  ~Chromium();
  Chromium(const Chromium&) = delete;
  Chromium& operator=(const Chromium&) = delete;

  // Starts `binary` headless (root-safe flags) with a new profile in `profile_dir`, a window of
  // width x height, and attaches to a new blank page.
  Status Launch(const std::string& binary, const std::string& profile_dir, int width, int height);

  // A CDP command; the result object, or the protocol's error.
  Result<JsonValue> Call(const std::string& method, const std::string& params_json = "{}",
                         std::chrono::milliseconds timeout = 10000ms);
  Status Navigate(const std::string& url);
  // The value of a JavaScript expression (returnByValue); an error for an exception.
  Result<JsonValue> Evaluate(const std::string& expression);
  // Polls `expression` until it is true, at most `timeout`.
  bool WaitFor(const std::string& expression, std::chrono::milliseconds timeout = 10000ms);
  // A left click at viewport pixel (x, y).
  Status Click(double x, double y);
  // The viewport as PNG bytes.
  Result<std::string> Screenshot();

  // Console errors and uncaught exceptions seen so far, as text.
  const std::vector<std::string>& page_errors() const { return page_errors_; }
  // alert/confirm/prompt dialogs the page opened; each is accepted (OK) at once.
  const std::vector<std::string>& dialogs() const { return dialogs_; }
  // Chromium's own stderr (for failure messages).
  std::string Log() const;

 private:
  void OnEvent(const JsonValue& message);

  pid_t pid_ = -1;
  std::string profile_dir_;
  std::unique_ptr<WsClient> socket_;
  int next_id_ = 1;
  std::vector<std::string> page_errors_;
  std::vector<std::string> dialogs_;
};

// Standard base64 (RFC 4648) to bytes; nullopt when malformed.
std::optional<std::string> Base64Decode(std::string_view text);

}  // namespace manifold::web::testing
