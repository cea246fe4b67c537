// The one place src/web includes Boost.Asio and Boost.Beast. Boost 1.74's awaitable.hpp uses
// std::exchange without including <utility> (PLATFORM.md), so <utility> comes first. Only .cpp
// files of src/web include this header (directly or through the internal session headers); the
// public server.h stays Asio-free.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <utility>

namespace manifold::web {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = boost::beast::http;
namespace websocket = boost::beast::websocket;
using tcp = boost::asio::ip::tcp;
using ErrorCode = boost::system::error_code;
using Request = http::request<http::string_body>;

}  // namespace manifold::web
