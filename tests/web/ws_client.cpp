#include "ws_client.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <random>

#include "support/socket_io.h"

namespace manifold::web::testing {

namespace {

using Clock = std::chrono::steady_clock;

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

WsClient::~WsClient() { Close(); }

void WsClient::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool WsClient::ConnectTcp(std::uint16_t port, int receive_buffer_bytes) {
  Close();
  eof_ = false;
  close_code_ = 0;
  buffer_.clear();
  port_ = port;
  fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) return false;
  if (receive_buffer_bytes > 0) {
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    Close();
    return false;
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  return true;
}

bool WsClient::SendRaw(std::string_view bytes) {
  return manifold::testing::SendAll(fd_, bytes, 3s);
}

bool WsClient::Fill(Clock::time_point deadline) {
  return manifold::testing::ReceiveSome(fd_, deadline, &buffer_, &eof_);
}

bool WsClient::Need(std::size_t n, Clock::time_point deadline) {
  while (buffer_.size() < n) {
    if (!Fill(deadline) && (eof_ || fd_ < 0 || Clock::now() >= deadline)) return false;
  }
  return true;
}

std::optional<HttpResponse> WsClient::ReadHttpResponse(Clock::time_point deadline) {
  std::size_t end;
  while ((end = buffer_.find("\r\n\r\n")) == std::string::npos) {
    if (!Fill(deadline) && (eof_ || fd_ < 0 || Clock::now() >= deadline)) return std::nullopt;
  }
  HttpResponse r;
  const std::string head = buffer_.substr(0, end);
  buffer_.erase(0, end + 4);
  std::size_t line_end = head.find("\r\n");
  const std::string status_line = head.substr(0, line_end);
  if (status_line.size() < 12 || status_line.compare(0, 5, "HTTP/") != 0) return std::nullopt;
  r.status = std::atoi(status_line.c_str() + 9);
  while (line_end != std::string::npos) {
    const std::size_t start = line_end + 2;
    line_end = head.find("\r\n", start);
    const std::string line =
        head.substr(start, line_end == std::string::npos ? std::string::npos : line_end - start);
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    r.headers[Lower(line.substr(0, colon))] = value;
  }
  return r;
}

bool WsClient::Connect(std::uint16_t port, const std::string& target,
                       const std::vector<std::string>& extra, int receive_buffer_bytes,
                       std::chrono::milliseconds timeout) {
  handshake_ = {};
  if (!ConnectTcp(port, receive_buffer_bytes)) return false;
  std::string request = "GET " + target + " HTTP/1.1\r\n";
  const bool has_host = std::any_of(extra.begin(), extra.end(), [](const std::string& h) {
    return Lower(h.substr(0, 5)) == "host:";
  });
  if (!has_host) request += "Host: 127.0.0.1:" + std::to_string(port) + "\r\n";
  request +=
      "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Version: 13\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n";
  for (const std::string& h : extra) request += h + "\r\n";
  request += "\r\n";
  if (!SendRaw(request)) return false;
  auto response = ReadHttpResponse(Clock::now() + timeout);
  if (!response) return false;
  handshake_ = *response;
  // RFC 6455 4.2.2: the accept value for this key (the RFC's own example).
  return handshake_.status == 101 &&
         handshake_.headers["sec-websocket-accept"] == "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=";
}

bool WsClient::SendFrame(int opcode, std::string_view payload, bool fin) {
  static std::mt19937 rng(12345);
  std::string frame;
  frame.push_back(static_cast<char>((fin ? 0x80 : 0x00) | (opcode & 0x0F)));
  const std::size_t n = payload.size();
  if (n < 126) {
    frame.push_back(static_cast<char>(0x80 | n));
  } else if (n < 65536) {
    frame.push_back(static_cast<char>(0x80 | 126));
    frame.push_back(static_cast<char>(n >> 8));
    frame.push_back(static_cast<char>(n & 0xFF));
  } else {
    frame.push_back(static_cast<char>(0x80 | 127));
    for (int k = 7; k >= 0; --k) frame.push_back(static_cast<char>((n >> (8 * k)) & 0xFF));
  }
  char mask[4];
  for (char& m : mask) m = static_cast<char>(rng() & 0xFF);
  frame.append(mask, 4);
  for (std::size_t i = 0; i < n; ++i) frame.push_back(static_cast<char>(payload[i] ^ mask[i % 4]));
  return SendRaw(frame);
}

std::optional<WsMessage> WsClient::Read(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  WsMessage message;
  bool in_message = false;
  while (true) {
    if (!Need(2, deadline)) return std::nullopt;
    const auto b0 = static_cast<unsigned char>(buffer_[0]);
    const auto b1 = static_cast<unsigned char>(buffer_[1]);
    std::size_t header = 2;
    std::uint64_t length = b1 & 0x7F;
    const bool masked = (b1 & 0x80) != 0;
    if (length == 126 || length == 127) {
      const std::size_t bytes = length == 126 ? 2 : 8;
      if (!Need(2 + bytes, deadline)) return std::nullopt;
      length = 0;
      for (std::size_t k = 0; k < bytes; ++k) {
        length = (length << 8) | static_cast<unsigned char>(buffer_[2 + k]);
      }
      header += bytes;
    }
    if (masked) header += 4;  // servers do not mask; tolerated anyway
    if (!Need(header + length, deadline)) return std::nullopt;
    std::string payload = buffer_.substr(header, length);
    if (masked) {
      for (std::size_t i = 0; i < payload.size(); ++i) payload[i] ^= buffer_[header - 4 + i % 4];
    }
    buffer_.erase(0, header + length);
    const int opcode = b0 & 0x0F;
    const bool fin = (b0 & 0x80) != 0;
    if (opcode == 0x8) {  // close
      close_code_ = payload.size() >= 2 ? (static_cast<unsigned char>(payload[0]) << 8) |
                                              static_cast<unsigned char>(payload[1])
                                        : 1005;
      SendFrame(0x8, payload.substr(0, 2), true);
      return std::nullopt;
    }
    if (opcode == 0x9) {  // ping
      SendFrame(0xA, payload, true);
      continue;
    }
    if (opcode == 0xA) continue;  // pong
    if (opcode == 0x1 || opcode == 0x2) {
      message = WsMessage{opcode == 0x2, std::move(payload)};
      in_message = true;
    } else if (opcode == 0x0 && in_message) {
      message.data += payload;
    }
    if (fin && in_message) return message;
  }
}

bool WsClient::WaitForClose(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!closed() && Clock::now() < deadline) {
    Read(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()));
  }
  return closed();
}

HttpResponse WsClient::Request(std::uint16_t port, const std::string& raw,
                               std::chrono::milliseconds timeout) {
  WsClient client;
  if (!client.ConnectTcp(port) || !client.SendRaw(raw)) return {};
  const auto deadline = Clock::now() + timeout;
  auto response = client.ReadHttpResponse(deadline);
  if (!response) return {};
  const std::size_t length = std::strtoul(response->headers["content-length"].c_str(), nullptr, 10);
  if (client.Need(length, deadline)) response->body = client.buffer_.substr(0, length);
  return *response;
}

HttpResponse WsClient::Get(std::uint16_t port, const std::string& target,
                           const std::vector<std::string>& extra) {
  std::string raw = "GET " + target + " HTTP/1.1\r\n";
  bool has_host = false;
  for (const std::string& h : extra) {
    raw += h + "\r\n";
    has_host = has_host || Lower(h.substr(0, 5)) == "host:";
  }
  if (!has_host) raw += "Host: 127.0.0.1:" + std::to_string(port) + "\r\n";
  raw += "Connection: close\r\n\r\n";
  return Request(port, raw);
}

}  // namespace manifold::web::testing
