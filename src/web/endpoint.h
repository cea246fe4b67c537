// Where the web server listens: `--web PORT`, `--web HOST:PORT` or `--web [v6]:PORT` (issue 16).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "common/result.h"

namespace manifold::web {

inline constexpr std::uint16_t kDefaultPort = 8080;

struct Endpoint {
  std::string host = "127.0.0.1";
  std::uint16_t port = kDefaultPort;  // 0 = any free port
};

// "8080" (host stays 127.0.0.1), "0.0.0.0:8080", "[::1]:8080". Errors: empty host, a port that
// is not a number in 0..65535, a v6 address without brackets.
Result<Endpoint> ParseEndpoint(std::string_view text);

// "host:port", brackets around a v6 host.
std::string ToString(const Endpoint& endpoint);

}  // namespace manifold::web
