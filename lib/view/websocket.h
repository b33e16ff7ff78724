#pragma once
/// @file websocket.h
/// A minimal HTTP + WebSocket (RFC 6455) server for `myospace interactive`, on POSIX
/// sockets, bound to 127.0.0.1 only. Single-threaded: the caller's loop calls poll()
/// between simulation steps, so the simulation, the page's commands and Ctrl-C are all
/// handled in one place without locks.
///
/// Why our own (~400 lines) and not a library: Debian's cpp-httplib has no WebSocket;
/// websocketpp (with asio) brings a threaded io_service the simulation loop would have to
/// synchronise with, and its 0.8 releases lag the asio in Debian. What the page needs is
/// small: GET / (the page), GET /ws (the upgrade: SHA-1 + base64 of the key), text
/// frames both ways, ping/pong and close.
///
/// What it serves: GET / -> the page (text/html); GET /ws with "Upgrade: websocket" -> the
/// WebSocket; anything else -> 404. A request whose Host is not 127.0.0.1:<port> or
/// localhost:<port>, or whose Origin (when sent) is not http://127.0.0.1:<port> or
/// http://localhost:<port>, is refused (403): another web site open in the same browser
/// cannot drive the simulation (DNS rebinding, cross-site WebSocket). Client messages
/// are text frames of at most kMaxMessageBytes (longer: the connection is closed with
/// 1009); binary frames are answered with an error and dropped; unmasked client frames
/// close the connection (1002), as RFC 6455 requires.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace myospace {

/// SHA-1 (FIPS 180-4) of `data`: 20 bytes.
std::string sha1(const std::string& data);
/// Base64 (RFC 4648, with padding).
std::string base64Encode(const std::string& bytes);
/// The Sec-WebSocket-Accept value for a Sec-WebSocket-Key (RFC 6455 section 4.2.2).
std::string webSocketAccept(const std::string& key);

constexpr size_t kMaxMessageBytes = 64 * 1024;
/// A client whose unsent output exceeds this gets no more frames until it drains.
constexpr size_t kMaxPendingBytes = 4 * 1024 * 1024;

class WebSocketServer {
 public:
  struct Message {
    int client = 0;  ///< id for send()
    std::string text;
  };

  /// Listens on 127.0.0.1:port (0: a free port). `page` is what GET / returns.
  /// @throws std::runtime_error when the port cannot be bound (naming it and why).
  WebSocketServer(int port, std::string page);
  ~WebSocketServer();
  WebSocketServer(const WebSocketServer&) = delete;
  WebSocketServer& operator=(const WebSocketServer&) = delete;

  int port() const { return m_port; }
  /// Serves for up to timeout_ms (returns early once a message arrived or a client
  /// connected): accepts connections, answers HTTP, completes upgrades, reads frames,
  /// writes pending output. Returns the text messages received.
  std::vector<Message> poll(int timeout_ms);
  /// Clients whose WebSocket opened since the last call (to send them the scene).
  std::vector<int> takeNewClients();
  /// Queues a text frame to one client / every WebSocket client (skipped for a client
  /// with more than kMaxPendingBytes unsent, unless `always`).
  void send(int client, const std::string& text, bool always = true);
  void broadcast(const std::string& text);
  size_t numClients() const;
  /// Sends close frames and flushes for up to timeout_ms.
  void closeAll(int timeout_ms);

 private:
  struct Client;
  void accept();
  void readFrom(Client& c, std::vector<Message>& out);
  void handleHttp(Client& c);
  void parseFrames(Client& c, std::vector<Message>& out);
  void queueFrame(Client& c, int opcode, const std::string& payload);
  void flush(Client& c);

  int m_listen = -1;
  int m_port = 0;
  std::string m_page;
  int m_next_id = 1;
  std::vector<Client*> m_clients;
  std::vector<int> m_new_clients;
};

}  // namespace myospace
