// The live session's HTTP and WebSocket server (web_server.h): Boost.Beast on one
// io_context run by one thread of its own. Everything below the public methods runs on
// that thread, so the server's state needs no locks; broadcast() and send() post onto it.
#include "live/web_server.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <future>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace irl::live {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using namespace std::chrono_literals;

constexpr std::size_t kRequestBodyLimit = 8 * 1024;
constexpr std::size_t kRequestHeaderLimit = 16 * 1024;
constexpr auto kHttpReadTimeout = 30s;
constexpr std::size_t kBinaryBacklogLimit = 8u << 20;  // then drop the oldest frames
constexpr std::size_t kBacklogHardLimit = 64u << 20;   // then give up on the client
constexpr std::size_t kReadChunk = 64u << 10;          // a WebSocket message is read in these
constexpr auto kCloseGrace = 500ms;                    // for close handshakes at stop()
constexpr auto kStopBackstop = 3s;                     // then the io_context is stopped
constexpr std::string_view kUnauthorized =
    "401: this page needs the session token printed by irl live";

bool token_equal(std::string_view given, std::string_view expected) {
  if (given.size() != expected.size()) return false;  // the length is no secret
  unsigned char diff = 0;
  for (std::size_t i = 0; i < given.size(); ++i)
    diff |= static_cast<unsigned char>(given[i] ^ expected[i]);
  return diff == 0;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Percent-decodes `in`. For a path (`path` true), an escape that decodes to '/', '\\'
/// or NUL, a raw backslash or a control character makes it fail.
std::optional<std::string> percent_decode(std::string_view in, bool path) {
  std::string out;
  out.reserve(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    char c = in[i];
    if (c == '%') {
      if (i + 2 >= in.size()) return std::nullopt;
      const int hi = hex_value(in[i + 1]);
      const int lo = hex_value(in[i + 2]);
      if (hi < 0 || lo < 0) return std::nullopt;
      c = static_cast<char>(hi * 16 + lo);
      i += 2;
      if (path && (c == '/' || c == '\\')) return std::nullopt;
    } else if (!path && c == '+') {
      c = ' ';
    }
    if (path && (c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f))
      return std::nullopt;
    out.push_back(c);
  }
  return out;
}

struct Target {
  std::string_view path;
  std::string_view query;
};

Target split_target(std::string_view target) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return {target, {}};
  return {target.substr(0, q), target.substr(q + 1)};
}

bool query_has_token(std::string_view query, std::string_view token) {
  bool found = false;
  while (!query.empty()) {
    const auto amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
    if (pair.substr(0, 6) != "token=") continue;
    const auto value = percent_decode(pair.substr(6), false);
    if (value && token_equal(*value, token)) found = true;
  }
  return found;
}

/// A request's target once its token is checked: `/TOKEN/live.js` (the page's own
/// addresses: the token is the path's first segment, so every relative address of the
/// page carries it and no cookie is needed) or `/live.js?token=TOKEN` (a client that is no
/// page) both ask for `/live.js`.
struct Resource {
  std::string_view path;  ///< below the token: "" for `/TOKEN`, "/" for `/TOKEN/`
  bool in_path = false;   ///< the token was the path's first segment
};

std::optional<Resource> resource_of(std::string_view target, std::string_view token) {
  const Target t = split_target(target);
  if (t.path.size() > 1 && t.path.front() == '/') {
    const std::string_view rest = t.path.substr(1);
    const auto slash = rest.find('/');
    const std::string_view first = rest.substr(0, slash);
    if (token_equal(first, token))
      return Resource{slash == std::string_view::npos ? std::string_view{} : rest.substr(slash), true};
  }
  if (query_has_token(t.query, token)) return Resource{t.path, false};
  return std::nullopt;
}

std::string content_type_for(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::map<std::string, std::string, std::less<>> types = {
      {".html", "text/html; charset=utf-8"},
      {".htm", "text/html; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".json", "application/json"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".jpeg", "image/jpeg"},
      {".svg", "image/svg+xml"},
      {".wasm", "application/wasm"},
      {".wav", "audio/wav"},
      {".txt", "text/plain; charset=utf-8"},
  };
  const auto it = types.find(ext);
  return it == types.end() ? "application/octet-stream" : it->second;
}

/// Reads a plain file (not through a symlink); nullopt if that fails.
std::optional<std::string> read_plain_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> out;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    std::string data;
    data.reserve(static_cast<std::size_t>(st.st_size));
    std::array<char, 64 * 1024> chunk{};
    for (;;) {
      const ssize_t n = ::read(fd, chunk.data(), chunk.size());
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;
      if (n == 0) {
        out = std::move(data);
        break;
      }
      data.append(chunk.data(), static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  return out;
}

/// A header's text fit to quote in a message: printable ASCII, at most 200 characters.
std::string printable(std::string_view text) {
  std::string out;
  for (const char c : text.substr(0, 200)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out;
}

/// A Host header fit to appear in the Content-Security-Policy (no ';' or spaces).
std::string safe_host(std::string_view host) {
  for (const char c : host) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == ':' ||
                    c == '[' || c == ']';
    if (!ok) return {};
  }
  return std::string(host);
}

/// A file of the UI folder, read when the server starts: nothing is opened by path
/// afterwards, so a file or folder replaced later (by a symlink, say) changes nothing.
struct ServedFile {
  std::shared_ptr<const std::string> content;
  std::string content_type;
};

/// The Origin a page of this server has when the request's Host is `host`: the page and
/// its socket share scheme, host and port. A page of another local server (another
/// port) has another; "" when the request names no host.
std::string own_origin(std::string_view host, bool secure) {
  return host.empty() ? std::string() : (secure ? "https://" : "http://") + std::string(host);
}

using TlsStream = beast::ssl_stream<beast::tcp_stream>;
template <class Stream>
constexpr bool kTls = std::is_same_v<Stream, TlsStream>;

struct Outgoing {
  std::shared_ptr<const std::string> data;
  bool binary = false;
};

}  // namespace

// --------------------------------------------------------------------------------------

struct WebServer::Impl {
  /// Any connection, so that stop() can close them all.
  class Connection {
   public:
    virtual ~Connection() = default;
    virtual void shutdown(bool graceful) = 0;
  };
  /// A page's WebSocket, whatever its stream.
  class Client : public Connection {
   public:
    virtual void queue(const Outgoing& message) = 0;
  };
  template <class Stream>
  class HttpSession;
  template <class Stream>
  class WsSession;

  Impl(WebServerOptions o, WebServerHandler h) : options(std::move(o)), handler(std::move(h)) {
    if (options.tls_certificate_pem.empty() != options.tls_key_pem.empty())
      throw std::runtime_error("irl live: HTTPS needs both a certificate and its key");
    if (options.tls_certificate_pem.empty()) return;
    tls.emplace(asio::ssl::context::tls_server);
    tls->set_options(asio::ssl::context::default_workarounds | asio::ssl::context::no_sslv2 |
                     asio::ssl::context::no_sslv3 | asio::ssl::context::no_tlsv1 |
                     asio::ssl::context::no_tlsv1_1);
    beast::error_code ec;
    tls->use_certificate_chain(asio::buffer(options.tls_certificate_pem), ec);
    if (!ec) tls->use_private_key(asio::buffer(options.tls_key_pem), asio::ssl::context::pem, ec);
    if (ec) throw std::runtime_error("irl live: the TLS certificate or key is refused: " + ec.message());
  }

  WebServerOptions options;
  WebServerHandler handler;
  std::optional<asio::ssl::context> tls;  ///< set: HTTPS and WSS only
  std::map<std::string, ServedFile, std::less<>> files;

  // Declared before everything that does I/O, so that it is destroyed last.
  asio::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  asio::steady_timer accept_retry{ioc};
  asio::steady_timer close_timer{ioc};
  std::uint16_t bound_port = 0;

  std::thread thread;
  std::promise<void> finished;
  std::future<void> finished_future;
  std::mutex lifecycle;  // start() and stop()
  bool started = false;
  bool stopped_flag = false;
  std::atomic<bool> accepting_messages{true};
  std::atomic<std::thread::id> server_thread{};

  // Server-thread state.
  bool stopping = false;
  int next_id = 1;
  std::map<int, std::shared_ptr<Client>> clients;
  std::vector<std::weak_ptr<Connection>> connections;

  void list_ui_dir();
  void serve(const std::string& url, const std::filesystem::path& file);
  void listen();
  void do_accept();
  void track(const std::shared_ptr<Connection>& c);
  void shutdown_all();
  void client_gone(int id);

  /// What the request asks for below its token; nullopt without the token.
  std::optional<Resource> authorised(const http::request<http::string_body>& req) const;
  /// Why a WebSocket upgrade from a page of another origin is refused ("": it is not).
  std::string foreign_origin(const http::request<http::string_body>& req) const;
  http::response<http::string_body> respond(const http::request<http::string_body>& req) const;
  http::response<http::string_body> refuse(const http::request<http::string_body>& req,
                                           http::status status, std::string body) const;
  void add_common_headers(http::response<http::string_body>& res,
                          const http::request<http::string_body>& req) const;

  void post_message(std::optional<int> client, std::string message, bool binary);

  template <class F>
  void call_handler(const F& f, const char* what) {
    try {
      f();
    } catch (const std::exception& e) {
      std::cerr << "irl live: web server " << what << " handler threw: " << e.what() << '\n';
    } catch (...) {
      std::cerr << "irl live: web server " << what << " handler threw\n";
    }
  }
};

// ---- WebSocket clients ----------------------------------------------------------------

template <class Stream>
class WebServer::Impl::WsSession final : public Client,
                                         public std::enable_shared_from_this<WsSession<Stream>> {
 public:
  WsSession(Impl& impl, Stream&& stream) : impl_(impl), ws_(std::move(stream)) {}

  void accept(http::request<http::string_body> req) {
    req_ = std::move(req);
    beast::get_lowest_layer(ws_).expires_never();  // the websocket's own timeouts from here
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.erase(http::field::server); }));
    // Messages are read in chunks and counted here (on_read), so that one over the limit
    // gets its error before the close; Beast's own limit lies beyond it, a backstop.
    ws_.read_message_max(impl_.options.max_message_bytes + kReadChunk + 1);
    ws_.async_accept(req_, [self = this->shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  void queue(const Outgoing& message) override {
    if (closing_ || too_big_ || id_ == 0) return;
    queue_.push_back(message);
    queued_bytes_ += message.data->size();
    // Too far behind: drop the oldest binary messages (frames) not yet being written.
    if (queued_bytes_ > kBinaryBacklogLimit) {
      auto it = queue_.begin();
      if (writing_) ++it;
      while (queued_bytes_ > kBinaryBacklogLimit && it != queue_.end()) {
        if (it->binary) {
          queued_bytes_ -= it->data->size();
          it = queue_.erase(it);
        } else {
          ++it;
        }
      }
    }
    if (queued_bytes_ > kBacklogHardLimit) {  // text only, and a client that reads none
      hard_close();
      return;
    }
    if (!writing_) write_next();
  }

  void shutdown(bool graceful) override {
    if (!graceful || id_ == 0 || closing_) {
      hard_close();
      return;
    }
    closing_ = true;
    ws_.async_close(websocket::close_code::going_away,
                    [self = this->shared_from_this()](beast::error_code) { self->hard_close(); });
  }

 private:
  void on_accept(beast::error_code ec) {
    if (ec || impl_.stopping) {
      hard_close();
      return;
    }
    id_ = impl_.next_id++;
    impl_.clients.emplace(id_, this->shared_from_this());
    if (impl_.handler.on_open) impl_.call_handler([&] { impl_.handler.on_open(id_); }, "on_open");
    do_read();
  }

  void do_read() {
    ws_.async_read_some(buffer_, kReadChunk, [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
      self->on_read(ec);
    });
  }

  void gone() {
    hard_close();
    if (!gone_) {
      gone_ = true;
      impl_.client_gone(id_);
    }
  }

  /// A message over the limit: an error message for the page, then the close (1009, too
  /// big) once it is written; nothing more is read or queued.
  void refuse_oversize() {
    queue({std::make_shared<const std::string>(
               "{\"type\":\"error\",\"message\":\"a message over " +
               std::to_string(impl_.options.max_message_bytes) +
               " bytes is refused, and the page's connection closes\"}"),
           false});
    too_big_ = true;
    buffer_.consume(buffer_.size());
    if (!writing_) close_too_big();
  }

  void close_too_big() {
    if (closing_) return;  // a close (the server's stop) is under way already
    closing_ = true;
    ws_.async_close(websocket::close_code::too_big,
                    [self = this->shared_from_this()](beast::error_code) { self->gone(); });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      gone();
      return;
    }
    if (buffer_.size() > impl_.options.max_message_bytes) {
      refuse_oversize();
      return;
    }
    if (!ws_.is_message_done()) {
      do_read();
      return;
    }
    if (impl_.handler.on_message && !closing_) {
      const auto data = buffer_.cdata();
      const std::string_view view(static_cast<const char*>(data.data()), data.size());
      const bool binary = ws_.got_binary();
      impl_.call_handler([&] { impl_.handler.on_message(id_, binary, view); }, "on_message");
    }
    buffer_.consume(buffer_.size());
    do_read();
  }

  void write_next() {
    if (queue_.empty() || closing_) return;
    writing_ = true;
    const Outgoing& front = queue_.front();
    ws_.binary(front.binary);
    ws_.async_write(asio::buffer(*front.data),
                    [self = this->shared_from_this()](beast::error_code ec, std::size_t) { self->on_write(ec); });
  }

  void on_write(beast::error_code ec) {
    writing_ = false;
    if (!queue_.empty()) {
      queued_bytes_ -= queue_.front().data->size();
      queue_.pop_front();
    }
    if (ec) {
      hard_close();
      return;
    }
    if (too_big_ && queue_.empty()) {
      close_too_big();
      return;
    }
    write_next();
  }

  void hard_close() {
    closing_ = true;
    queue_.clear();
    queued_bytes_ = 0;
    beast::error_code ignored;
    auto& socket = beast::get_lowest_layer(ws_).socket();
    if (socket.is_open()) {
      socket.shutdown(tcp::socket::shutdown_both, ignored);
      socket.close(ignored);
    }
  }

  Impl& impl_;
  websocket::stream<Stream> ws_;
  http::request<http::string_body> req_;
  beast::flat_buffer buffer_;
  std::deque<Outgoing> queue_;
  std::size_t queued_bytes_ = 0;
  int id_ = 0;  // 0 until the upgrade is done
  bool writing_ = false;
  bool closing_ = false;
  bool too_big_ = false;  // refused a message over the limit: closing after its error
  bool gone_ = false;
};

// ---- HTTP -----------------------------------------------------------------------------

template <class Stream>
class WebServer::Impl::HttpSession final : public Connection,
                                           public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  /// The socket, and for HTTPS the TLS context.
  template <class... Args>
  HttpSession(Impl& impl, Args&&... args) : impl_(impl), stream_(std::forward<Args>(args)...) {}

  void run() {
    if constexpr (kTls<Stream>) {
      beast::get_lowest_layer(stream_).expires_after(kHttpReadTimeout);
      stream_.async_handshake(asio::ssl::stream_base::server, [self = this->shared_from_this()](beast::error_code ec) {
        if (ec || self->impl_.stopping) return self->shutdown(false);  // not TLS, or refused
        self->do_read();
      });
    } else {
      do_read();
    }
  }

  void shutdown(bool) override {
    if (moved_) return;
    beast::error_code ignored;
    beast::get_lowest_layer(stream_).socket().shutdown(tcp::socket::shutdown_both, ignored);
    beast::get_lowest_layer(stream_).close();
  }

 private:
  void do_read() {
    parser_.emplace();
    parser_->body_limit(kRequestBodyLimit);
    parser_->header_limit(kRequestHeaderLimit);
    beast::get_lowest_layer(stream_).expires_after(kHttpReadTimeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = this->shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec || impl_.stopping) {  // end of stream, timeout, too large, malformed: just close
      shutdown(false);
      return;
    }
    http::request<http::string_body> req = parser_->release();
    parser_.reset();
    if (websocket::is_upgrade(req)) {
      const std::optional<Resource> asked = impl_.authorised(req);
      if (const std::string refusal = asked ? impl_.foreign_origin(req) : ""; !refusal.empty()) {
        response_ = impl_.refuse(req, http::status::forbidden, refusal);
        http::async_write(stream_, response_, [self = this->shared_from_this()](beast::error_code wec, std::size_t) {
          self->on_write(wec);
        });
        return;
      }
      if (asked && asked->path == "/ws") {
        moved_ = true;
        auto ws = std::make_shared<WsSession<Stream>>(impl_, std::move(stream_));
        impl_.track(ws);
        ws->accept(std::move(req));
        return;
      }
    }
    response_ = impl_.respond(req);
    http::async_write(stream_, response_, [self = this->shared_from_this()](beast::error_code wec, std::size_t) {
      self->on_write(wec);
    });
  }

  void on_write(beast::error_code ec) {
    if (ec || !response_.keep_alive() || impl_.stopping) {
      shutdown(false);
      return;
    }
    response_ = {};
    do_read();
  }

  Impl& impl_;
  Stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  http::response<http::string_body> response_;
  bool moved_ = false;  // the stream went to a WebSocket session
};

// ---- Impl -----------------------------------------------------------------------------

void WebServer::Impl::list_ui_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::canonical(options.ui_dir, ec);
  if (ec || !fs::is_directory(root, ec))
    throw std::runtime_error("irl live: the UI folder " + options.ui_dir.string() +
                             " does not exist or is not a folder");
  // Plain files only: symlinks (to files or folders) are skipped, and so are hidden
  // entries and node_modules (the page's test tooling, not the page).
  fs::recursive_directory_iterator it(root, fs::directory_options::none, ec);
  if (ec) throw std::runtime_error("irl live: cannot list the UI folder " + root.string() + ": " + ec.message());
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) throw std::runtime_error("irl live: cannot list the UI folder " + root.string() + ": " + ec.message());
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    const auto status = it->symlink_status(ec);
    if (ec) continue;
    if (name.empty() || name.front() == '.' || name == "node_modules") {
      if (fs::is_directory(status)) it.disable_recursion_pending();
      continue;
    }
    if (!fs::is_regular_file(status)) continue;  // symlinks, sockets, ...; folders recurse
    const std::string rel = p.lexically_relative(root).generic_string();
    if (rel.empty() || rel.find('\\') != std::string::npos) continue;
    serve("/" + rel, p);
  }
  // MediaPipe Pose (docs/gestures.md), installed by npm beside the page: only these
  // files of the package, by exact name, as /mediapipe/pose/NAME; a name that is not a
  // plain file there (absent, a symlink) is not served.
  static constexpr std::array<std::string_view, 12> kMediaPipePose = {
      "pose.js",
      "pose_solution_packed_assets_loader.js",
      "pose_solution_packed_assets.data",
      "pose_solution_simd_wasm_bin.js",
      "pose_solution_simd_wasm_bin.wasm",
      "pose_solution_simd_wasm_bin.data",
      "pose_solution_wasm_bin.js",
      "pose_solution_wasm_bin.wasm",
      "pose_web.binarypb",
      "pose_landmark_lite.tflite",
      "pose_landmark_full.tflite",
      "pose_landmark_heavy.tflite"};
  const fs::path package = root / "node_modules" / "@mediapipe" / "pose";
  for (const std::string_view name : kMediaPipePose) {
    const fs::path p = package / name;
    if (fs::is_regular_file(fs::symlink_status(p, ec)) && !ec)
      serve("/mediapipe/pose/" + std::string(name), p);
  }
}

void WebServer::Impl::serve(const std::string& url, const std::filesystem::path& file) {
  // Read now (not through a symlink); a file that cannot be read is not served.
  if (auto content = read_plain_file(file))
    files.emplace(url, ServedFile{std::make_shared<const std::string>(std::move(*content)),
                                  content_type_for(file)});
}

void WebServer::Impl::listen() {
  const std::string where = options.address + ":" + std::to_string(options.port);
  beast::error_code ec;
  const auto address = asio::ip::make_address(options.address, ec);
  if (ec) throw std::runtime_error("irl live: cannot listen on " + where + ": bad address (" + ec.message() + ")");
  const tcp::endpoint endpoint(address, options.port);
  auto fail = [&](const char* step) {
    throw std::runtime_error("irl live: cannot listen on " + where + ": " + step + ": " + ec.message());
  };
  if (acceptor.open(endpoint.protocol(), ec); ec) fail("open");
  if (acceptor.set_option(asio::socket_base::reuse_address(true), ec); ec) fail("set_option");
  if (acceptor.bind(endpoint, ec); ec) fail("bind");
  if (acceptor.listen(asio::socket_base::max_listen_connections, ec); ec) fail("listen");
  bound_port = acceptor.local_endpoint(ec).port();
  if (ec) fail("local_endpoint");
}

void WebServer::Impl::do_accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (stopping || !acceptor.is_open()) return;
    if (ec) {  // e.g. out of file descriptors: try again shortly, without spinning
      accept_retry.expires_after(100ms);
      accept_retry.async_wait([this](beast::error_code wec) {
        if (!wec && !stopping) do_accept();
      });
      return;
    }
    if (tls) {
      auto session = std::make_shared<HttpSession<TlsStream>>(*this, std::move(socket), *tls);
      track(session);
      session->run();
    } else {
      auto session = std::make_shared<HttpSession<beast::tcp_stream>>(*this, std::move(socket));
      track(session);
      session->run();
    }
    do_accept();
  });
}

void WebServer::Impl::track(const std::shared_ptr<Connection>& c) {
  connections.erase(std::remove_if(connections.begin(), connections.end(),
                                   [](const std::weak_ptr<Connection>& w) { return w.expired(); }),
                    connections.end());
  connections.push_back(c);
}

void WebServer::Impl::client_gone(int id) {
  if (id == 0) return;
  clients.erase(id);
  if (handler.on_close) call_handler([&] { handler.on_close(id); }, "on_close");
  if (stopping && clients.empty()) close_timer.cancel();
}

void WebServer::Impl::shutdown_all() {
  stopping = true;
  beast::error_code ignored;
  acceptor.close(ignored);
  accept_retry.cancel();
  for (const auto& weak : connections)
    if (auto c = weak.lock()) c->shutdown(true);
  connections.clear();
  if (!clients.empty()) {
    close_timer.expires_after(kCloseGrace);
    close_timer.async_wait([this](beast::error_code ec) {
      if (ec) return;
      std::vector<std::shared_ptr<Client>> left;
      for (auto& [id, c] : clients) left.push_back(c);
      for (auto& c : left) c->shutdown(false);
    });
  }
}

std::string WebServer::Impl::foreign_origin(const http::request<http::string_body>& req) const {
  const auto origin = req[http::field::origin];
  if (origin.empty()) return "";  // not a browser's page (a browser always sends it)
  const auto host = req[http::field::host];
  const std::string own = own_origin(std::string_view(host.data(), host.size()), tls.has_value());
  const std::string_view given(origin.data(), origin.size());
  if (!own.empty() && given == own) return "";
  return "403: a page of " + printable(given) + " may not open this session (only its own page, " +
         printable(own) + ")";
}

http::response<http::string_body> WebServer::Impl::refuse(const http::request<http::string_body>& req,
                                                          http::status status, std::string body) const {
  http::response<http::string_body> res;
  res.version(req.version());
  res.keep_alive(false);
  add_common_headers(res, req);
  res.result(status);
  res.set(http::field::content_type, "text/plain; charset=utf-8");
  res.content_length(body.size());
  res.body() = std::move(body);
  return res;
}

std::optional<Resource> WebServer::Impl::authorised(const http::request<http::string_body>& req) const {
  return resource_of(std::string_view(req.target().data(), req.target().size()), options.token);
}

void WebServer::Impl::add_common_headers(http::response<http::string_body>& res,
                                         const http::request<http::string_body>& req) const {
  res.set(http::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  res.set("Referrer-Policy", "no-referrer");  // the token is in the page's URL
  const auto host_header = req[http::field::host];
  const std::string host = safe_host(std::string_view(host_header.data(), host_header.size()));
  std::string connect = "'self'";
  if (!host.empty()) connect += (tls ? " wss://" : " ws://") + host;
  res.set("Content-Security-Policy",
          "default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; connect-src " +
              connect +
              "; img-src 'self' blob: data:; media-src 'self' blob: data:; font-src 'self'; "
              "base-uri 'none'; form-action 'none'; frame-ancestors 'none'");
}

http::response<http::string_body> WebServer::Impl::respond(const http::request<http::string_body>& req) const {
  http::response<http::string_body> res;
  res.version(req.version());
  res.keep_alive(req.keep_alive());
  add_common_headers(res, req);
  auto text = [&](http::status status, std::string body) {
    res.result(status);
    res.set(http::field::content_type, "text/plain; charset=utf-8");
    res.content_length(body.size());
    if (req.method() != http::verb::head) res.body() = std::move(body);
  };

  const std::optional<Resource> asked = authorised(req);
  if (!asked) {
    text(http::status::unauthorized, std::string(kUnauthorized));
    return res;
  }
  if (req.method() != http::verb::get && req.method() != http::verb::head) {
    res.set(http::field::allow, "GET, HEAD");
    text(http::status::method_not_allowed, "405: only GET and HEAD");
    return res;
  }
  // The page lives at /TOKEN/, so that its relative addresses (scripts, the worklet,
  // MediaPipe's files, the socket) carry the token: /TOKEN and the query's /?token=
  // (the address irl live printed before) are sent there.
  const bool page = asked->path.empty() || asked->path == "/" || asked->path == "/index.html";
  if (page && (!asked->in_path || asked->path.empty())) {
    res.result(http::status::see_other);
    res.set(http::field::location, "/" + options.token + "/");
    res.content_length(0);
    return res;
  }
  std::optional<std::string> path = percent_decode(asked->path, true);
  if (path && *path == "/") path = "/index.html";
  const auto it = path ? files.find(*path) : files.end();
  if (it == files.end()) {
    text(http::status::not_found, "404: not found");
    return res;
  }
  res.result(http::status::ok);
  res.set(http::field::content_type, it->second.content_type);
  res.content_length(it->second.content->size());
  if (req.method() != http::verb::head) res.body() = *it->second.content;
  return res;
}

void WebServer::Impl::post_message(std::optional<int> client, std::string message, bool binary) {
  if (!accepting_messages.load(std::memory_order_acquire)) return;
  Outgoing out{std::make_shared<const std::string>(std::move(message)), binary};
  // A message for one page sent from the server's own thread (the handler's on_open: the
  // page's hello) is queued at once, so that it is the page's first message: a
  // broadcast posted meanwhile (the agent's next ask) is queued after it, not before.
  if (client && server_thread.load() == std::this_thread::get_id()) {
    if (stopping) return;
    const auto it = clients.find(*client);
    if (it != clients.end()) it->second->queue(out);
    return;
  }
  asio::post(ioc, [this, client, out = std::move(out)] {
    if (stopping) return;
    if (client) {
      const auto it = clients.find(*client);
      if (it != clients.end()) it->second->queue(out);
      return;
    }
    for (auto& [id, c] : clients) c->queue(out);
  });
}

// ---- WebServer ------------------------------------------------------------------------

WebServer::WebServer(WebServerOptions options, WebServerHandler handler)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(handler))) {
  if (impl_->options.token.empty()) throw std::runtime_error("irl live: the web server needs a token");
  impl_->list_ui_dir();
  impl_->listen();
}

WebServer::~WebServer() { stop(); }

void WebServer::start() {
  std::lock_guard lock(impl_->lifecycle);
  if (impl_->started || impl_->stopped_flag) return;
  impl_->started = true;
  impl_->finished_future = impl_->finished.get_future();
  impl_->do_accept();
  impl_->thread = std::thread([impl = impl_.get()] {
    impl->server_thread.store(std::this_thread::get_id());
    for (;;) {
      try {
        impl->ioc.run();
        break;
      } catch (const std::exception& e) {
        std::cerr << "irl live: web server: " << e.what() << '\n';
      }
    }
    impl->server_thread.store(std::thread::id{});
    impl->finished.set_value();
  });
}

void WebServer::stop() {
  if (std::this_thread::get_id() == impl_->server_thread.load()) {
    // Called from a handler, on the server's thread: shut down now; whoever destroys
    // the server (on another thread) joins it.
    impl_->accepting_messages.store(false, std::memory_order_release);
    if (!impl_->stopping) impl_->shutdown_all();
    return;
  }
  std::lock_guard lock(impl_->lifecycle);
  if (impl_->stopped_flag) return;
  impl_->stopped_flag = true;
  impl_->accepting_messages.store(false, std::memory_order_release);
  if (!impl_->started) {
    beast::error_code ignored;
    impl_->acceptor.close(ignored);
    return;
  }
  asio::post(impl_->ioc, [impl = impl_.get()] {
    if (!impl->stopping) impl->shutdown_all();
  });
  if (impl_->finished_future.wait_for(kStopBackstop) != std::future_status::ready) impl_->ioc.stop();
  impl_->thread.join();
  impl_->clients.clear();
  impl_->connections.clear();
}

std::uint16_t WebServer::port() const { return impl_->bound_port; }

void WebServer::broadcast(std::string message, bool binary) {
  impl_->post_message(std::nullopt, std::move(message), binary);
}

void WebServer::send(int client, std::string message, bool binary) {
  impl_->post_message(client, std::move(message), binary);
}

std::string random_token() {
  std::array<unsigned char, 16> bytes{};
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::getrandom(bytes.data() + got, bytes.size() - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got < bytes.size()) {  // no getrandom(2): the device
    got = 0;
    const int fd = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      while (got < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        got += static_cast<std::size_t>(n);
      }
      ::close(fd);
    }
    if (got < bytes.size()) throw std::runtime_error("irl live: no system random source for the token");
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  token.reserve(32);
  for (const unsigned char b : bytes) {
    token.push_back(kHex[b >> 4]);
    token.push_back(kHex[b & 0xf]);
  }
  return token;
}

}  // namespace irl::live
