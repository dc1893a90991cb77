// Test clients of the live session's web server (core/src/live/web_server.h): one HTTP
// request on a fresh connection, a WebSocket client and a half-sent request held open.
// Each drives its own io_context with a bound on every wait, so that no test can hang.
// Beast stays in web_client.cpp: the tests that use these compile without it.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace irl::live::test {

/// A reply, or the error that stopped the exchange (`error` empty when there was none).
struct Reply {
  std::string error;
  unsigned status = 0;
  std::string body;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string header(const std::string& name) const;
};

/// One HTTP request (`method` as on the request line: GET, HEAD, POST...) on a fresh
/// connection to 127.0.0.1:`port`, with `cookie` as its Cookie header if not empty.
Reply request(std::uint16_t port, const std::string& target, const std::string& cookie = {},
              const std::string& method = "GET");

/// A WebSocket client of the server.
class WsClient {
 public:
  /// Connects and upgrades at `target` (with `cookie` as the upgrade's Cookie header and
  /// `origin` as its Origin, each if not empty); ok() says whether the upgrade was accepted.
  WsClient(std::uint16_t port, const std::string& target, const std::string& cookie = {},
           const std::string& origin = {});
  ~WsClient();
  WsClient(const WsClient&) = delete;
  WsClient& operator=(const WsClient&) = delete;

  bool ok() const;
  std::string error() const;
  /// The server's answer to the upgrade: its status and body.
  unsigned response_status() const;
  std::string response_body() const;

  /// Sends one message; the error, or empty.
  std::string write(const std::string& data, bool binary);

  struct Message {
    std::string error;    // empty when a message was read
    bool closed = false;  // the server closed the socket (see close_code())
    bool binary = false;
    std::string data;
  };
  Message read(std::chrono::milliseconds limit = std::chrono::milliseconds(5000));
  /// The close code the server sent (RFC 6455: 1009 is "message too big").
  int close_code() const;
  /// Closes the connection at once (no closing handshake).
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A connection that sends `text` (a request cut short) and then stays open, idle.
class IdleConnection {
 public:
  IdleConnection(std::uint16_t port, const std::string& text);
  ~IdleConnection();
  IdleConnection(const IdleConnection&) = delete;
  IdleConnection& operator=(const IdleConnection&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace irl::live::test
