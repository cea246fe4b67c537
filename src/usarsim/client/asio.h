// The one place usarsim/client includes Boost.Asio; only its .cpp files include this header.
// Boost 1.74's awaitable.hpp uses std::exchange without including <utility> (PLATFORM.md), so
// <utility> comes first (kept there against include sorting).
#pragma once

// clang-format off
#include <utility>
// clang-format on

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

namespace manifold::usarsim::client {

namespace asio = boost::asio;
using tcp = boost::asio::ip::tcp;
using ErrorCode = boost::system::error_code;

}  // namespace manifold::usarsim::client
