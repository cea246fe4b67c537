// Test support: blocking-with-deadline I/O on a non-blocking socket, for the tests' own clients
// (the simulator's line client, the web tests' WebSocket client).
#pragma once

#include <chrono>
#include <string>
#include <string_view>

namespace manifold::testing {

using SocketClock = std::chrono::steady_clock;

// Milliseconds from now to `deadline`, 0 when it has passed (poll's timeout).
int MillisLeft(SocketClock::time_point deadline);

// Sends all of `bytes` on `fd`, waiting for room until `timeout`; false on an error or timeout.
bool SendAll(int fd, std::string_view bytes, std::chrono::milliseconds timeout);

// Appends what `fd` has (waiting until `deadline`) to *buffer: true when bytes came. *eof is set
// when the peer closed or the socket failed.
bool ReceiveSome(int fd, SocketClock::time_point deadline, std::string* buffer, bool* eof);

}  // namespace manifold::testing
