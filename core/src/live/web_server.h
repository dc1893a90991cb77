// The live session's edge (docs/live.md, "Security" and "The WebSocket protocol"):
// an HTTP and WebSocket server on Boost.Beast that serves the UI folder's files and
// carries the page's messages. Every request and upgrade must carry the session
// token: the page lives at /TOKEN/ (so its relative addresses carry it; no cookie,
// which a browser would send to every port of the host), and a client that is no page
// may give it as the query's `token=`; without it the answer is 401 and nothing else. Only the files found in the UI folder at start
// are served, by exact name. The server parses nothing of the protocol itself: it
// bounds each message's size and hands text and binary messages to the handler,
// which owns the protocol.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace irl::live {

struct WebServerOptions {
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;  ///< 0: any free port (see WebServer::port)
  std::string token;       ///< required on every request
  std::filesystem::path ui_dir;
  std::size_t max_message_bytes = 2u << 20;  ///< larger WebSocket messages close the client
  /// Both set (PEM): HTTPS and WSS only, with this certificate (chain) and key
  /// (tls_certificate.h); the page's own origin is then https://HOST:PORT.
  std::string tls_certificate_pem, tls_key_pem;
};

/// What the server tells its owner. Called on the server's thread: keep it short.
struct WebServerHandler {
  /// A page connected (after the token check); `client` is its id.
  std::function<void(int client)> on_open;
  /// A text (`binary` false) or binary message from `client`.
  std::function<void(int client, bool binary, std::string_view data)> on_message;
  std::function<void(int client)> on_close;
};

class WebServer final {
 public:
  /// Lists the UI folder and binds; a port in use or an address that cannot be bound
  /// throws std::runtime_error naming it.
  WebServer(WebServerOptions options, WebServerHandler handler);
  ~WebServer();  ///< stops and joins
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  /// Starts serving on a thread of its own.
  void start();
  /// Stops accepting, closes every client and joins the thread.
  void stop();
  /// The port bound (the one chosen when the options said 0).
  std::uint16_t port() const;

  /// Queues a message for every connected page (thread-safe, never blocks). A page
  /// that falls behind by more than a few megabytes has its oldest binary messages
  /// dropped first (frames), never text.
  void broadcast(std::string message, bool binary = false);
  /// Queues a message for one page (thread-safe; ignored if it has gone). Sent from the
  /// handler's on_open, it is that page's first message, before any broadcast.
  void send(int client, std::string message, bool binary = false);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A random token of 128 bits as 32 hex digits, from the system's random source.
std::string random_token();

}  // namespace irl::live
