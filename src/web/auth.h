// Who may watch and who may act (issue 16, "Security"), as pure functions of strings:
//   - a token always exists (given, or generated at start); every action must carry it;
//   - on a loopback bind anyone on this machine may watch without it; on any other bind the
//     WebSocket itself needs it (?token=...);
//   - on a loopback bind the Host header must name a loopback host (a page of another site
//     that re-binds its DNS name to 127.0.0.1 then fails), and a browser's Origin, when sent,
//     must be the page's own host (cross-site WebSocket hijacking).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace manifold::web {

// 32 hex digits (128 bits) from std::random_device.
std::string GenerateToken();

// Equal, in time independent of where they differ; false when `expected` is empty.
bool TokenMatches(std::string_view given, std::string_view expected);

// 127.0.0.0/8, ::1 (also written in full or as ::ffff:127.x.x.x) and "localhost".
bool IsLoopbackHost(std::string_view host);

// Anonymous (read-only, token-less) viewers are allowed exactly on loopback binds.
inline bool AnonymousViewingAllowed(std::string_view bind_address) {
  return IsLoopbackHost(bind_address);
}

// "host", "host:port", "[v6]" or "[v6]:port" -> host (without brackets); nullopt when malformed.
std::optional<std::string> HostOfAuthority(std::string_view authority);

// The Host header of a request to a loopback bind: a loopback host (any port).
bool LoopbackHostHeaderAllowed(std::string_view host_header);

// No Origin (not a browser), or exactly http://<Host header>.
bool OriginAllowed(std::string_view origin, std::string_view host_header);

// The percent-decoded value of `name` in the query of a request target ("/ws?token=ab&x=1");
// nullopt when absent or badly encoded.
std::optional<std::string> QueryParameter(std::string_view target, std::string_view name);

// The target without its query ("/ws?token=x" -> "/ws").
std::string_view TargetPath(std::string_view target);

}  // namespace manifold::web
