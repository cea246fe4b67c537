// The one place sim/server includes Boost.Asio. Boost 1.74's awaitable.hpp uses std::exchange
// without including <utility> (PLATFORM.md), so <utility> comes first. Only .cpp files of
// sim/server include this header; the public server.h stays Asio-free.
#pragma once

#include <boost/asio/bind_executor.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/write.hpp>
#include <utility>

namespace manifold::sim::server {

namespace asio = boost::asio;
using tcp = boost::asio::ip::tcp;
using ErrorCode = boost::system::error_code;

}  // namespace manifold::sim::server
