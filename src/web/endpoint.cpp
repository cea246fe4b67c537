#include "web/endpoint.h"

#include <charconv>

namespace manifold::web {

namespace {

Result<std::uint16_t> ParsePort(std::string_view text, std::string_view whole) {
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value > 65535) {
    return Error{"the port must be a number from 0 to 65535", "--web " + std::string(whole)};
  }
  return static_cast<std::uint16_t>(value);
}

}  // namespace

Result<Endpoint> ParseEndpoint(std::string_view text) {
  const std::string where = "--web " + std::string(text);
  Endpoint endpoint;
  std::string_view port = text;
  if (!text.empty() && text.front() == '[') {
    const std::size_t close = text.find("]:");
    if (close == std::string_view::npos || close == 1) {
      return Error{"expected [ADDRESS]:PORT", where};
    }
    endpoint.host = std::string(text.substr(1, close - 1));
    port = text.substr(close + 2);
  } else if (const std::size_t colon = text.find(':'); colon != std::string_view::npos) {
    if (text.find(':', colon + 1) != std::string_view::npos) {
      return Error{"an IPv6 address needs brackets: [ADDRESS]:PORT", where};
    }
    if (colon == 0) return Error{"empty host before ':'", where};
    endpoint.host = std::string(text.substr(0, colon));
    port = text.substr(colon + 1);
  }
  auto number = ParsePort(port, text);
  if (!number) return number.error();
  endpoint.port = *number;
  return endpoint;
}

std::string ToString(const Endpoint& endpoint) {
  const bool v6 = endpoint.host.find(':') != std::string::npos;
  return (v6 ? "[" + endpoint.host + "]" : endpoint.host) + ":" + std::to_string(endpoint.port);
}

}  // namespace manifold::web
