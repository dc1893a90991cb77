#include "web_client.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cctype>
#include <functional>
#include <optional>

namespace irl::live::test {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using namespace std::chrono_literals;

/// Runs one asynchronous operation on `ioc` to its end, at most `limit`; on a timeout
/// the stream is closed (`close`) and the error is timed_out.
template <class Start, class Close>
beast::error_code run_bounded(asio::io_context& ioc, Start start, Close close,
                              std::chrono::milliseconds limit = 5000ms) {
  std::optional<beast::error_code> result;
  ioc.restart();
  start([&result](beast::error_code ec, auto&&...) { result = ec; });
  ioc.run_for(limit);
  if (result) return *result;
  close();
  ioc.restart();
  ioc.run_for(1000ms);
  return asio::error::timed_out;
}

std::string message_of(const beast::error_code& ec) { return ec ? ec.message() : std::string(); }

Reply failed(const beast::error_code& ec) {
  Reply reply;
  reply.error = ec.message();
  return reply;
}

tcp::endpoint local(std::uint16_t port) { return {asio::ip::make_address("127.0.0.1"), port}; }

}  // namespace

std::string Reply::header(const std::string& name) const {
  const auto it = headers.find(name);
  return it == headers.end() ? std::string() : it->second;
}

Reply request(std::uint16_t port, const std::string& target, const std::string& cookie,
              const std::string& method) {
  asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  auto close = [&] { stream.close(); };
  Reply reply;
  const tcp::endpoint endpoint = local(port);
  beast::error_code ec = run_bounded(ioc, [&](auto h) { stream.async_connect(endpoint, h); }, close);
  if (ec) return failed(ec);
  http::request<http::empty_body> req;
  req.method_string(method);
  req.target(target);
  req.version(11);
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  if (!cookie.empty()) req.set(http::field::cookie, cookie);
  ec = run_bounded(ioc, [&](auto h) { http::async_write(stream, req, h); }, close);
  if (ec) return failed(ec);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64u << 20);
  if (method == "HEAD") parser.skip(true);
  ec = run_bounded(ioc, [&](auto h) { http::async_read(stream, buffer, parser, h); }, close);
  if (ec) return failed(ec);
  const auto& res = parser.get();
  reply.status = res.result_int();
  reply.body = res.body();
  for (const auto& field : res) {
    std::string name(field.name_string());
    for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    reply.headers[name] = std::string(field.value());
  }
  close();
  return reply;
}

struct WsClient::Impl {
  asio::io_context ioc;
  websocket::stream<beast::tcp_stream> ws{ioc};
  websocket::response_type response;
  beast::error_code ec;
  std::function<void()> close_fn() {
    return [this] { beast::get_lowest_layer(ws).close(); };
  }
};

WsClient::WsClient(std::uint16_t port, const std::string& target, const std::string& cookie,
                   const std::string& origin)
    : impl_(std::make_unique<Impl>()) {
  Impl& i = *impl_;
  const tcp::endpoint endpoint = local(port);
  auto& layer = beast::get_lowest_layer(i.ws);
  i.ec = run_bounded(i.ioc, [&](auto h) { layer.async_connect(endpoint, h); }, i.close_fn());
  if (i.ec) return;
  i.ws.read_message_max(64u << 20);
  i.ws.set_option(websocket::stream_base::decorator([cookie, origin](websocket::request_type& req) {
    if (!cookie.empty()) req.set(http::field::cookie, cookie);
    if (!origin.empty()) req.set(http::field::origin, origin);
  }));
  i.ec = run_bounded(
      i.ioc,
      [&](auto h) { i.ws.async_handshake(i.response, "127.0.0.1:" + std::to_string(port), target, h); },
      i.close_fn());
}

WsClient::~WsClient() { close(); }

bool WsClient::ok() const { return !impl_->ec; }
std::string WsClient::error() const { return message_of(impl_->ec); }
unsigned WsClient::response_status() const { return impl_->response.result_int(); }
std::string WsClient::response_body() const { return impl_->response.body(); }

std::string WsClient::write(const std::string& data, bool binary) {
  Impl& i = *impl_;
  i.ws.binary(binary);
  return message_of(
      run_bounded(i.ioc, [&](auto h) { i.ws.async_write(asio::buffer(data), h); }, i.close_fn()));
}

WsClient::Message WsClient::read(std::chrono::milliseconds limit) {
  Impl& i = *impl_;
  Message m;
  beast::flat_buffer buffer;
  const beast::error_code ec =
      run_bounded(i.ioc, [&](auto h) { i.ws.async_read(buffer, h); }, i.close_fn(), limit);
  if (ec) {
    m.error = ec.message();
    m.closed = ec == websocket::error::closed;
  } else {
    m.binary = i.ws.got_binary();
    m.data = beast::buffers_to_string(buffer.data());
  }
  return m;
}

int WsClient::close_code() const { return static_cast<int>(impl_->ws.reason().code); }

void WsClient::close() { beast::get_lowest_layer(impl_->ws).close(); }

struct IdleConnection::Impl {
  asio::io_context ioc;
  tcp::socket socket{ioc};
};

IdleConnection::IdleConnection(std::uint16_t port, const std::string& text)
    : impl_(std::make_unique<Impl>()) {
  impl_->socket.connect(local(port));
  asio::write(impl_->socket, asio::buffer(text));
}

IdleConnection::~IdleConnection() = default;

}  // namespace irl::live::test
