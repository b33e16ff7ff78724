#include "view/websocket.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>

namespace myospace {

// ---- SHA-1, base64 ----

std::string sha1(const std::string& data) {
  uint32_t h[5] = {0x67452301, 0xEFCDAB89, 0x98BADCFE, 0x10325476, 0xC3D2E1F0};
  std::string m = data;
  const uint64_t bits = static_cast<uint64_t>(data.size()) * 8;
  m += static_cast<char>(0x80);
  while (m.size() % 64 != 56) m += '\0';
  for (int k = 7; k >= 0; --k) m += static_cast<char>((bits >> (8 * k)) & 0xff);
  auto rotl = [](uint32_t x, int n) { return (x << n) | (x >> (32 - n)); };
  for (size_t chunk = 0; chunk < m.size(); chunk += 64) {
    uint32_t w[80];
    for (int i = 0; i < 16; ++i)
      w[i] = (uint32_t(uint8_t(m[chunk + 4 * i])) << 24) | (uint32_t(uint8_t(m[chunk + 4 * i + 1])) << 16) |
             (uint32_t(uint8_t(m[chunk + 4 * i + 2])) << 8) | uint32_t(uint8_t(m[chunk + 4 * i + 3]));
    for (int i = 16; i < 80; ++i) w[i] = rotl(w[i - 3] ^ w[i - 8] ^ w[i - 14] ^ w[i - 16], 1);
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4];
    for (int i = 0; i < 80; ++i) {
      uint32_t f, k;
      if (i < 20) f = (b & c) | (~b & d), k = 0x5A827999;
      else if (i < 40) f = b ^ c ^ d, k = 0x6ED9EBA1;
      else if (i < 60) f = (b & c) | (b & d) | (c & d), k = 0x8F1BBCDC;
      else f = b ^ c ^ d, k = 0xCA62C1D6;
      const uint32_t t = rotl(a, 5) + f + e + k + w[i];
      e = d;
      d = c;
      c = rotl(b, 30);
      b = a;
      a = t;
    }
    h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e;
  }
  std::string out;
  for (uint32_t v : h)
    for (int k = 3; k >= 0; --k) out += static_cast<char>((v >> (8 * k)) & 0xff);
  return out;
}

std::string base64Encode(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8) | uint8_t(bytes[i + 2]);
    out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63], out += table[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8);
    out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63], out += '=';
  }
  return out;
}

std::string webSocketAccept(const std::string& key) {
  return base64Encode(sha1(key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11"));
}

// ---- server ----

struct WebSocketServer::Client {
  int fd = -1;
  int id = 0;
  bool websocket = false;
  bool closing = false;  // close after the output is flushed
  std::string in, out;
  std::string fragments;  // a text message arriving in continuation frames
  bool in_text = false;
};

namespace {

void setNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

}  // namespace

WebSocketServer::WebSocketServer(int port, std::string page) : m_page(std::move(page)) {
  m_listen = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (m_listen < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(m_listen, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1 only
  if (::bind(m_listen, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(m_listen, 16) != 0) {
    const std::string why = std::strerror(errno);
    ::close(m_listen);
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + why);
  }
  socklen_t length = sizeof address;
  ::getsockname(m_listen, reinterpret_cast<sockaddr*>(&address), &length);
  m_port = ntohs(address.sin_port);
  setNonBlocking(m_listen);
}

WebSocketServer::~WebSocketServer() {
  for (Client* c : m_clients) {
    ::close(c->fd);
    delete c;
  }
  if (m_listen >= 0) ::close(m_listen);
}

size_t WebSocketServer::numClients() const {
  size_t n = 0;
  for (const Client* c : m_clients) n += c->websocket && !c->closing;
  return n;
}

std::vector<int> WebSocketServer::takeNewClients() {
  std::vector<int> out;
  out.swap(m_new_clients);
  return out;
}

void WebSocketServer::accept() {
  for (;;) {
    const int fd = ::accept4(m_listen, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) return;
    const int yes = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    Client* c = new Client;
    c->fd = fd;
    c->id = m_next_id++;
    m_clients.push_back(c);
  }
}

void WebSocketServer::queueFrame(Client& c, int opcode, const std::string& payload) {
  std::string& o = c.out;
  o += static_cast<char>(0x80 | opcode);
  const size_t n = payload.size();
  if (n < 126) {
    o += static_cast<char>(n);
  } else if (n < 65536) {
    o += static_cast<char>(126);
    o += static_cast<char>((n >> 8) & 0xff);
    o += static_cast<char>(n & 0xff);
  } else {
    o += static_cast<char>(127);
    for (int k = 7; k >= 0; --k) o += static_cast<char>((static_cast<uint64_t>(n) >> (8 * k)) & 0xff);
  }
  o += payload;
}

void WebSocketServer::send(int client, const std::string& text, bool always) {
  for (Client* c : m_clients)
    if (c->id == client && c->websocket && !c->closing && (always || c->out.size() <= kMaxPendingBytes)) {
      queueFrame(*c, 1, text);
      flush(*c);
    }
}

void WebSocketServer::broadcast(const std::string& text) {
  for (Client* c : m_clients)
    if (c->websocket && !c->closing && c->out.size() <= kMaxPendingBytes) {
      queueFrame(*c, 1, text);
      flush(*c);
    }
}

void WebSocketServer::flush(Client& c) {
  while (!c.out.empty()) {
    const ssize_t n = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
    if (n <= 0) {
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
      c.closing = true;
      c.out.clear();
      return;
    }
    c.out.erase(0, static_cast<size_t>(n));
  }
}

void WebSocketServer::handleHttp(Client& c) {
  const size_t end = c.in.find("\r\n\r\n");
  if (end == std::string::npos) {
    if (c.in.size() > 16384) c.closing = true;  // no request is that long
    return;
  }
  const std::string head = c.in.substr(0, end);
  c.in.erase(0, end + 4);
  std::string method, path, host, origin, upgrade, key;
  size_t line_end = head.find("\r\n");
  const std::string request = head.substr(0, line_end);
  {
    const size_t a = request.find(' '), b = request.find(' ', a + 1);
    if (a != std::string::npos) method = request.substr(0, a);
    if (a != std::string::npos && b != std::string::npos) path = request.substr(a + 1, b - a - 1);
  }
  while (line_end != std::string::npos) {
    const size_t start = line_end + 2;
    line_end = head.find("\r\n", start);
    const std::string line = head.substr(start, line_end == std::string::npos ? std::string::npos : line_end - start);
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string name = lower(trim(line.substr(0, colon)));
    const std::string value = trim(line.substr(colon + 1));
    if (name == "host") host = value;
    else if (name == "origin") origin = value;
    else if (name == "upgrade") upgrade = lower(value);
    else if (name == "sec-websocket-key") key = value;
  }
  auto reply = [&](const char* status, const char* type, const std::string& body) {
    c.out += std::string("HTTP/1.1 ") + status + "\r\nContent-Type: " + type + "\r\nContent-Length: " +
             std::to_string(body.size()) + "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n" + body;
    c.closing = true;
  };
  const std::string port = std::to_string(m_port);
  const bool host_ok = host == "127.0.0.1:" + port || host == "localhost:" + port;
  const bool origin_ok = origin.empty() || origin == "http://127.0.0.1:" + port || origin == "http://localhost:" + port;
  if (method != "GET") return reply("405 Method Not Allowed", "text/plain", "only GET\n");
  if (!host_ok || !origin_ok)
    return reply("403 Forbidden", "text/plain", "this server answers pages of http://127.0.0.1:" + port + " only\n");
  if ((path == "/" || path == "/index.html") && upgrade.empty())
    return reply("200 OK", "text/html; charset=utf-8", m_page);
  if (path == "/ws" && upgrade == "websocket" && !key.empty()) {
    c.out += "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Accept: " +
             webSocketAccept(key) + "\r\n\r\n";
    c.websocket = true;
    m_new_clients.push_back(c.id);
    return;
  }
  reply("404 Not Found", "text/plain", "not found: " + path + "\n");
}

void WebSocketServer::parseFrames(Client& c, std::vector<Message>& out) {
  for (;;) {
    const std::string& b = c.in;
    if (b.size() < 2) return;
    const bool fin = (uint8_t(b[0]) & 0x80) != 0;
    const int opcode = uint8_t(b[0]) & 0x0f;
    const bool masked = (uint8_t(b[1]) & 0x80) != 0;
    uint64_t length = uint8_t(b[1]) & 0x7f;
    size_t at = 2;
    if (length == 126) {
      if (b.size() < 4) return;
      length = (uint64_t(uint8_t(b[2])) << 8) | uint8_t(b[3]);
      at = 4;
    } else if (length == 127) {
      if (b.size() < 10) return;
      length = 0;
      for (int k = 0; k < 8; ++k) length = (length << 8) | uint8_t(b[2 + k]);
      at = 10;
    }
    auto closeWith = [&](int code, const std::string& why) {
      std::string payload;
      payload += static_cast<char>((code >> 8) & 0xff);
      payload += static_cast<char>(code & 0xff);
      payload += why.substr(0, 120);
      queueFrame(c, 8, payload);
      c.closing = true;
      c.in.clear();
    };
    if (!masked) return closeWith(1002, "client frames must be masked");
    if (length > kMaxMessageBytes || c.fragments.size() + length > kMaxMessageBytes)
      return closeWith(1009, "message too big");
    if (b.size() < at + 4 + length) return;
    const char* mask = b.data() + at;
    std::string payload = b.substr(at + 4, static_cast<size_t>(length));
    for (size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>(payload[i] ^ mask[i % 4]);
    c.in.erase(0, at + 4 + static_cast<size_t>(length));
    switch (opcode) {
      case 0x1:  // text
      case 0x0:  // continuation
        if (opcode == 0x1) {
          c.fragments.clear();
          c.in_text = true;
        }
        if (!c.in_text) break;  // a continuation of a binary message: dropped
        c.fragments += payload;
        if (fin) {
          out.push_back({c.id, c.fragments});
          c.fragments.clear();
          c.in_text = false;
        }
        break;
      case 0x2:  // binary
        c.in_text = false;
        queueFrame(c, 1, "{\"type\":\"error\",\"message\":\"binary messages are not accepted; send JSON text\"}");
        break;
      case 0x8:  // close: echo it
        queueFrame(c, 8, payload.substr(0, 2));
        c.closing = true;
        c.in.clear();
        return;
      case 0x9:  // ping
        queueFrame(c, 0xA, payload);
        break;
      case 0xA:  // pong
        break;
      default:
        return closeWith(1002, "unknown opcode");
    }
  }
}

void WebSocketServer::readFrom(Client& c, std::vector<Message>& out) {
  char buffer[16384];
  for (;;) {
    const ssize_t n = ::recv(c.fd, buffer, sizeof buffer, 0);
    if (n > 0) {
      if (!c.closing) c.in.append(buffer, static_cast<size_t>(n));
      if (c.in.size() > 4 * kMaxMessageBytes) break;  // parsed below, which refuses what is too big
      continue;
    }
    if (n == 0) {
      c.closing = true;
      c.out.clear();
    } else if (errno != EAGAIN && errno != EWOULDBLOCK) {
      c.closing = true;
      c.out.clear();
    }
    break;
  }
  if (c.closing && c.in.empty()) return;
  if (!c.websocket) handleHttp(c);
  if (c.websocket && !c.closing) parseFrames(c, out);
}

std::vector<WebSocketServer::Message> WebSocketServer::poll(int timeout_ms) {
  std::vector<Message> out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(std::max(0, timeout_ms));
  for (;;) {
    std::vector<pollfd> fds;
    fds.push_back({m_listen, POLLIN, 0});
    for (Client* c : m_clients) fds.push_back({c->fd, static_cast<short>(POLLIN | (c->out.empty() ? 0 : POLLOUT)), 0});
    const int left = static_cast<int>(
        std::max<long>(0, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count()));
    const int ready = ::poll(fds.data(), fds.size(), left);
    if (ready < 0 && errno != EINTR) break;
    if (ready > 0) {
      if (fds[0].revents & POLLIN) accept();
      for (size_t k = 1; k < fds.size(); ++k) {
        Client& c = *m_clients[k - 1];
        if (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) readFrom(c, out);
        flush(c);
      }
    }
    // drop clients that are done
    for (size_t k = 0; k < m_clients.size();) {
      Client* c = m_clients[k];
      if (c->closing && c->out.empty()) {
        ::close(c->fd);
        delete c;
        m_clients.erase(m_clients.begin() + static_cast<long>(k));
      } else {
        ++k;
      }
    }
    if (ready < 0 || !out.empty() || !m_new_clients.empty() || std::chrono::steady_clock::now() >= deadline) break;
  }
  return out;
}

void WebSocketServer::closeAll(int timeout_ms) {
  for (Client* c : m_clients) {
    if (c->websocket && !c->closing) queueFrame(*c, 8, std::string("\x03\xe9", 2));  // 1001 going away
    c->closing = true;
    flush(*c);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::chrono::steady_clock::now() < deadline) {
    bool pending = false;
    for (Client* c : m_clients) {
      flush(*c);
      pending = pending || !c->out.empty();
    }
    if (!pending) break;
    ::usleep(5000);
  }
}

}  // namespace myospace
