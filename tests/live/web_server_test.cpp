// The live session's web server (core/src/live/web_server.h): the token on every
// request and upgrade, only the UI folder's files by exact name, and the WebSocket
// clients' messages both ways. The clients (web_client.h) bound every wait, so that no
// test can hang.
#include "live/web_server.h"
#include "test_support.h"
#include "web_client.h"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using irl::live::WebServer;
using irl::live::WebServerHandler;
using irl::live::WebServerOptions;
using irl::live::test::IdleConnection;
using irl::live::test::Reply;
using irl::live::test::request;
using irl::live::test::WsClient;

const std::string kToken = "0123456789abcdef0123456789abcdef";
const std::string kUnauthorized = "401: this page needs the session token printed by irl live";
const std::string kSecret = "TOP SECRET CONTENT";

fs::path fresh_dir(const std::string& name) { return irl::test::temp_dir(name); }

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

/// What the server told its handler, with bounded waits.
struct Events {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<int> opened, closed;
  struct Message {
    int client;
    bool binary;
    std::string data;
  };
  std::vector<Message> messages;

  WebServerHandler handler() {
    WebServerHandler h;
    h.on_open = [this](int client) {
      std::lock_guard lock(mutex);
      opened.push_back(client);
      changed.notify_all();
    };
    h.on_message = [this](int client, bool binary, std::string_view data) {
      std::lock_guard lock(mutex);
      messages.push_back({client, binary, std::string(data)});
      changed.notify_all();
    };
    h.on_close = [this](int client) {
      std::lock_guard lock(mutex);
      closed.push_back(client);
      changed.notify_all();
    };
    return h;
  }
  template <class Pred>
  bool wait(Pred pred, std::chrono::milliseconds limit = 5000ms) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, limit, [&] { return pred(); });
  }
};

class WebServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fresh_dir("web-server");
    ui_ = root_ / "ui";
    write_file(ui_ / "index.html", "<!doctype html><title>irl live</title>");
    write_file(ui_ / "live.js", "console.log('live');");
    write_file(ui_ / "style.css", "body{}");
    write_file(ui_ / "data.json", "{}");
    write_file(ui_ / "module.wasm", std::string("\0asm", 4));
    write_file(ui_ / "blob.bin", "bytes");
    write_file(ui_ / "sub" / "icon.svg", "<svg/>");
    write_file(root_ / "secret.txt", kSecret);
    write_file(root_ / "outside" / "secret.txt", kSecret);
    fs::create_symlink(root_ / "secret.txt", ui_ / "link.txt");
    fs::create_directory_symlink(root_ / "outside", ui_ / "outdir");
  }
  void TearDown() override {
    server_.reset();
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  WebServer& start(std::size_t max_message_bytes = 2u << 20) {
    WebServerOptions options;
    options.token = kToken;
    options.ui_dir = ui_;
    options.max_message_bytes = max_message_bytes;
    server_ = std::make_unique<WebServer>(options, events_.handler());
    server_->start();
    return *server_;
  }
  std::uint16_t port() const { return server_->port(); }
  std::string ws_target() const { return "/" + kToken + "/ws"; }

  fs::path root_, ui_;
  Events events_;
  std::unique_ptr<WebServer> server_;
};

void expect_refused(const Reply& r) {
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.status, 401u);
  EXPECT_EQ(r.body, kUnauthorized);
  EXPECT_EQ(r.header("set-cookie"), "");
  EXPECT_EQ(r.body.find(kSecret), std::string::npos);
  EXPECT_EQ(r.body.find("<!doctype"), std::string::npos);
}

void expect_not_found(const Reply& r) {
  if (!r.error.empty()) return;  // a target the HTTP parser refuses: the connection is closed
  EXPECT_EQ(r.status, 404u);
  EXPECT_EQ(r.body.find(kSecret), std::string::npos);
}

TEST_F(WebServerTest, NoTokenIs401WithTheExactBody) {
  start();
  expect_refused(request(port(), "/"));
  expect_refused(request(port(), "/index.html"));
  expect_refused(request(port(), "/nothing-here"));
  expect_refused(request(port(), "/index.html", {}, "POST"));
}

TEST_F(WebServerTest, WrongTokenIs401) {
  start();
  expect_refused(request(port(), "/index.html?token=ffffffffffffffffffffffffffffffff"));
  expect_refused(request(port(), "/index.html?token=" + kToken.substr(0, 31)));
  expect_refused(request(port(), "/index.html?token=" + kToken + "0"));
  expect_refused(request(port(), "/index.html?tok=" + kToken));
  expect_refused(request(port(), "/ffffffffffffffffffffffffffffffff/index.html"));
  expect_refused(request(port(), "/" + kToken.substr(0, 31) + "/index.html"));
  expect_refused(request(port(), "/" + kToken + "0/index.html"));
  expect_refused(request(port(), "/x/" + kToken + "/index.html"));  // not the first segment
  expect_refused(request(port(), "/index.html/" + kToken));
  expect_refused(request(port(), "/index.html", "other=" + kToken));
}

// There is no cookie: one holding the token would be sent to every port of the host, so
// to any other local server the person opens. A cookie is no token, and none is set.
TEST_F(WebServerTest, ACookieIsNoToken) {
  start();
  expect_refused(request(port(), "/live.js", "a=b; irl_token=" + kToken + "; c=d"));
  expect_refused(request(port(), "/index.html", "irl_token=" + kToken));
  WsClient c(port(), "/ws", "irl_token=" + kToken);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.response_status(), 401u);
  for (const std::string& target : {"/" + kToken + "/", "/" + kToken + "/live.js", "/live.js?token=" + kToken,
                                   "/?token=" + kToken, "/" + kToken}) {
    const Reply r = request(port(), target);
    ASSERT_EQ(r.error, "") << target;
    EXPECT_EQ(r.header("set-cookie"), "") << target;
  }
}

TEST_F(WebServerTest, TokenInPathServesThePage) {
  start();
  const Reply r = request(port(), "/" + kToken + "/");
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.status, 200u);
  EXPECT_EQ(r.body, "<!doctype html><title>irl live</title>");
  EXPECT_EQ(request(port(), "/" + kToken + "/index.html").body, r.body);
  EXPECT_EQ(r.header("cache-control"), "no-store");
  EXPECT_EQ(r.header("x-content-type-options"), "nosniff");
  const std::string csp = r.header("content-security-policy");
  EXPECT_NE(csp.find("script-src 'self' 'wasm-unsafe-eval'"), std::string::npos) << csp;
  EXPECT_NE(csp.find("connect-src 'self' ws://127.0.0.1:" + std::to_string(port())), std::string::npos) << csp;
  EXPECT_NE(csp.find("img-src 'self' blob: data:"), std::string::npos) << csp;
  EXPECT_NE(csp.find("media-src 'self' blob: data:"), std::string::npos) << csp;
  EXPECT_NE(csp.find("default-src 'none'"), std::string::npos) << csp;
}

// The page's relative addresses carry the token in their path; a client that is no page
// may give it in the query.
TEST_F(WebServerTest, TokenInPathOrQueryServesAFile) {
  start();
  for (const std::string& target : {"/" + kToken + "/live.js", "/live.js?token=" + kToken}) {
    const Reply r = request(port(), target);
    ASSERT_EQ(r.error, "") << target;
    EXPECT_EQ(r.status, 200u) << target;
    EXPECT_EQ(r.body, "console.log('live');") << target;
  }
  EXPECT_EQ(request(port(), "/" + kToken + "/sub/icon.svg").body, "<svg/>");
}

// The page lives at /TOKEN/ (so that its relative addresses resolve below the token):
// the address with the token in the query, or without the final slash, is sent there.
TEST_F(WebServerTest, PageAddressesElsewhereAreRedirectedBelowTheToken) {
  start();
  for (const std::string& target : {"/?token=" + kToken, "/index.html?token=" + kToken, "/" + kToken,
                                   "/" + kToken + "?token=" + kToken}) {
    const Reply r = request(port(), target);
    ASSERT_EQ(r.error, "") << target;
    EXPECT_EQ(r.status, 303u) << target;
    EXPECT_EQ(r.header("location"), "/" + kToken + "/") << target;
    EXPECT_EQ(r.body.find("<!doctype"), std::string::npos) << target;
  }
}

// The files are read at start: an edit shows once the server starts again.
TEST_F(WebServerTest, RootServesIndexAndEditsShowAfterARestart) {
  start();
  Reply r = request(port(), "/" + kToken + "/");
  EXPECT_EQ(r.status, 200u);
  EXPECT_EQ(r.body, "<!doctype html><title>irl live</title>");
  write_file(ui_ / "index.html", "edited");
  r = request(port(), "/" + kToken + "/");
  EXPECT_EQ(r.body, "<!doctype html><title>irl live</title>");
  server_.reset();
  start();
  r = request(port(), "/" + kToken + "/");
  EXPECT_EQ(r.body, "edited");
}

TEST_F(WebServerTest, HeadGivesTheHeadersOnly) {
  start();
  const Reply r = request(port(), "/live.js?token=" + kToken, {}, "HEAD");
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.status, 200u);
  EXPECT_EQ(r.body, "");
  EXPECT_EQ(r.header("content-length"), std::to_string(std::string("console.log('live');").size()));
}

TEST_F(WebServerTest, ContentTypes) {
  start();
  const std::map<std::string, std::string> expected = {
      {"/index.html", "text/html"},   {"/live.js", "text/javascript"},   {"/style.css", "text/css"},
      {"/data.json", "application/json"}, {"/module.wasm", "application/wasm"},
      {"/sub/icon.svg", "image/svg+xml"}, {"/blob.bin", "application/octet-stream"}};
  for (const auto& [path, type] : expected) {
    const Reply r = request(port(), "/" + kToken + path);
    EXPECT_EQ(r.status, 200u) << path;
    EXPECT_EQ(r.header("content-type").substr(0, type.size()), type) << path;
  }
}

TEST_F(WebServerTest, PathTraversalAndUnlistedFilesAre404) {
  start();
  write_file(ui_ / "late.txt", "added after start");
  for (const std::string path :
       {"/../secret.txt", "/%2e%2e/secret.txt", "/..%2fsecret.txt", "/%2E%2E%2Fsecret.txt", "//etc/passwd",
        "/%00", "/index.html%00", "/sub%2ficon.svg", "/sub\\icon.svg", "/sub%5cicon.svg", "/late.txt",
        "/link.txt", "/outdir/secret.txt", "/ui/index.html", "/%", "/%zz", "/index.html/", "/./index.html",
        "/sub/../index.html"}) {
    SCOPED_TRACE(path);
    expect_not_found(request(port(), path + "?token=" + kToken));
    expect_not_found(request(port(), "/" + kToken + path));
  }
  // Absolute-form targets are not in the list either.
  expect_not_found(request(port(), "http://127.0.0.1/etc/passwd?token=" + kToken));
  expect_not_found(request(port(), (root_ / "secret.txt").string() + "?token=" + kToken));
  // While the listed ones are served, including one in a subfolder.
  EXPECT_EQ(request(port(), "/sub/icon.svg?token=" + kToken).status, 200u);
  EXPECT_EQ(request(port(), "/%69ndex.html?token=" + kToken).status, 200u);
}

TEST_F(WebServerTest, MediaPipePoseFilesAreServedByExactNameOnly) {
  const fs::path pkg = ui_ / "node_modules" / "@mediapipe" / "pose";
  write_file(pkg / "pose.js", "// pose");
  write_file(pkg / "pose_landmark_lite.tflite", "TFL3");
  write_file(pkg / "index.d.ts", "declare");
  write_file(ui_ / "node_modules" / "other" / "x.js", "other");
  fs::create_symlink(root_ / "secret.txt", pkg / "pose_web.binarypb");
  start();
  const Reply js = request(port(), "/mediapipe/pose/pose.js?token=" + kToken);
  EXPECT_EQ(js.status, 200u);
  EXPECT_EQ(js.body, "// pose");
  EXPECT_EQ(js.header("content-type"), "text/javascript; charset=utf-8");
  EXPECT_NE(js.header("content-security-policy").find("script-src 'self' 'wasm-unsafe-eval'"),
            std::string::npos);
  EXPECT_EQ(request(port(), "/mediapipe/pose/pose_landmark_lite.tflite?token=" + kToken).body, "TFL3");
  // Without the token nothing, as for every file.
  expect_refused(request(port(), "/mediapipe/pose/pose.js"));
  // The package's other files, other packages, node_modules by its own path, a
  // symlinked model, a listed name that is absent, and traversal: 404.
  for (const std::string path :
       {"/mediapipe/pose/index.d.ts", "/node_modules/@mediapipe/pose/pose.js",
        "/node_modules/other/x.js", "/mediapipe/pose/pose_web.binarypb",
        "/mediapipe/pose/pose_landmark_full.tflite", "/mediapipe/pose/../../index.html",
        "/mediapipe/pose/%2e%2e/pose/pose.js", "/mediapipe/pose/", "/mediapipe/pose"}) {
    SCOPED_TRACE(path);
    expect_not_found(request(port(), path + "?token=" + kToken));
  }
}

TEST_F(WebServerTest, OnlyGetAndHead) {
  start();
  for (const std::string verb : {"POST", "PUT", "DELETE", "OPTIONS"}) {
    const Reply r = request(port(), "/" + kToken + "/index.html", {}, verb);
    EXPECT_EQ(r.status, 405u) << verb;
    EXPECT_EQ(r.body.find("<!doctype"), std::string::npos);
  }
}

TEST_F(WebServerTest, WebSocketUpgradeWithoutTokenIs401) {
  start();
  {
    WsClient c(port(), "/ws");
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.response_status(), 401u);
    EXPECT_EQ(c.response_body(), kUnauthorized);
  }
  {
    WsClient c(port(), "/ws?token=ffffffffffffffffffffffffffffffff");
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.response_status(), 401u);
  }
  {
    WsClient c(port(), "/other?token=" + kToken);  // the token, but not the socket's path
    EXPECT_FALSE(c.ok());
  }
  std::this_thread::sleep_for(100ms);
  std::lock_guard lock(events_.mutex);
  EXPECT_TRUE(events_.opened.empty());
  EXPECT_TRUE(events_.messages.empty());
}

TEST_F(WebServerTest, MessagesReachTheHandlerWithClientAndFlag) {
  start();
  WsClient a(port(), ws_target());
  ASSERT_TRUE(a.ok()) << a.error();
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 1; }));
  WsClient b(port(), ws_target());
  ASSERT_TRUE(b.ok()) << b.error();
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 2; }));
  EXPECT_EQ(events_.opened, (std::vector<int>{1, 2}));

  ASSERT_EQ(a.write(R"({"type":"pause"})", false), "");
  ASSERT_TRUE(events_.wait([&] { return events_.messages.size() == 1; }));  // then in order
  ASSERT_EQ(b.write(std::string("RIFF\0\x01", 6), true), "");
  ASSERT_TRUE(events_.wait([&] { return events_.messages.size() == 2; }));
  std::lock_guard lock(events_.mutex);
  EXPECT_EQ(events_.messages[0].client, 1);
  EXPECT_FALSE(events_.messages[0].binary);
  EXPECT_EQ(events_.messages[0].data, R"({"type":"pause"})");
  EXPECT_EQ(events_.messages[1].client, 2);
  EXPECT_TRUE(events_.messages[1].binary);
  EXPECT_EQ(events_.messages[1].data, std::string("RIFF\0\x01", 6));
}

// What on_open sends a page (its hello) is that page's first message, even when a
// broadcast was posted just before (the agent's ask, sent from another thread while the
// page connected): a hello after the ask told the page that nobody was asking.
TEST_F(WebServerTest, WhatOnOpenSendsComesBeforeEveryBroadcast) {
  WebServerHandler handler;
  WebServer* server_ptr = nullptr;
  handler.on_open = [&](int client) {
    server_ptr->broadcast("broadcast");  // posted first
    server_ptr->send(client, "hello");
  };
  WebServerOptions options;
  options.token = kToken;
  options.ui_dir = ui_;
  WebServer server(options, handler);
  server_ptr = &server;
  server.start();
  WsClient c(server.port(), ws_target());
  ASSERT_TRUE(c.ok()) << c.error();
  auto m = c.read();
  ASSERT_EQ(m.error, "");
  EXPECT_EQ(m.data, "hello");
  m = c.read();
  EXPECT_EQ(m.data, "broadcast");
}

TEST_F(WebServerTest, TokenInQueryUpgradesToo) {
  start();
  WsClient c(port(), "/ws?token=" + kToken);
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_TRUE(events_.wait([&] { return events_.opened.size() == 1; }));
}

TEST_F(WebServerTest, BroadcastReachesEveryClientAndSendOnlyOne) {
  WebServer& server = start();
  WsClient a(port(), ws_target());
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 1; }));
  WsClient b(port(), ws_target());
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 2; }));

  server.broadcast(R"({"type":"hello"})");
  server.broadcast(std::string("\xff\xd8jpeg", 6), true);
  for (WsClient* c : {&a, &b}) {
    auto m = c->read();
    ASSERT_EQ(m.error, "");
    EXPECT_FALSE(m.binary);
    EXPECT_EQ(m.data, R"({"type":"hello"})");
    m = c->read();
    ASSERT_EQ(m.error, "");
    EXPECT_TRUE(m.binary);
    EXPECT_EQ(m.data, std::string("\xff\xd8jpeg", 6));
  }

  server.send(2, "only for b");
  server.send(99, "for nobody");
  server.broadcast("after");
  auto m = b.read();
  EXPECT_EQ(m.data, "only for b");
  m = b.read();
  EXPECT_EQ(m.data, "after");
  m = a.read();
  EXPECT_EQ(m.data, "after");  // not "only for b"
}

TEST_F(WebServerTest, OversizeMessageGetsItsErrorThenClosesThatClientOnly) {
  start(1024);
  WsClient big(port(), ws_target());
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 1; }));
  WsClient fine(port(), ws_target());
  ASSERT_TRUE(big.ok() && fine.ok());
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 2; }));

  ASSERT_EQ(fine.write(std::string(1024, 'x'), false), "");  // at the limit: fine
  ASSERT_TRUE(events_.wait([&] { return events_.messages.size() == 1; }));
  (void)big.write(std::string(1025, 'y'), true);
  const auto error = big.read();  // what docs/live.md promises, before the close
  EXPECT_FALSE(error.closed) << error.error;
  EXPECT_FALSE(error.binary);
  EXPECT_NE(error.data.find("\"type\":\"error\""), std::string::npos) << error.data;
  EXPECT_NE(error.data.find("over 1024 bytes"), std::string::npos) << error.data;
  const auto m = big.read();
  EXPECT_TRUE(m.closed) << m.error;
  EXPECT_EQ(big.close_code(), 1009);  // too big
  EXPECT_TRUE(events_.wait([&] { return events_.closed.size() == 1; }));
  {
    std::lock_guard lock(events_.mutex);
    EXPECT_EQ(events_.closed, std::vector<int>{1});
    EXPECT_EQ(events_.messages.size(), 1u);
  }

  ASSERT_EQ(fine.write("still here", false), "");
  ASSERT_TRUE(events_.wait([&] { return events_.messages.size() == 2; }));
  std::lock_guard lock(events_.mutex);
  EXPECT_EQ(events_.messages[1].client, 2);
  EXPECT_EQ(events_.messages[1].data, "still here");
}

// Messages are read in chunks of 64 KiB: one of many chunks at the limit arrives whole,
// one a chunk over it gets the error and the close, and the server held no more of it.
TEST_F(WebServerTest, MessagesOfManyChunksArriveWholeUpToTheLimit) {
  start(300u << 10);
  WsClient c(port(), ws_target());
  ASSERT_TRUE(c.ok());
  std::string at_limit(300u << 10, 'a');
  at_limit[1000] = 'b';
  ASSERT_EQ(c.write(at_limit, true), "");
  ASSERT_TRUE(events_.wait([&] { return events_.messages.size() == 1; }));
  {
    std::lock_guard lock(events_.mutex);
    EXPECT_EQ(events_.messages[0].data, at_limit);
    EXPECT_TRUE(events_.messages[0].binary);
  }
  (void)c.write(std::string(4u << 20, 'z'), true);
  const auto error = c.read();
  EXPECT_NE(error.data.find("over 307200 bytes"), std::string::npos) << error.data << error.error;
  EXPECT_TRUE(c.read().closed);
  EXPECT_EQ(c.close_code(), 1009);
  std::lock_guard lock(events_.mutex);
  EXPECT_EQ(events_.messages.size(), 1u);
}

// Another local page (another port's origin) is refused the socket, even with the token;
// the page's own origin, and a client that is no browser (no Origin), are not.
TEST_F(WebServerTest, UpgradeFromAnotherOriginIsRefused) {
  start();
  const std::string own = "http://127.0.0.1:" + std::to_string(port());
  for (const std::string& origin : {std::string("http://127.0.0.1:1"), std::string("http://localhost:") +
                                        std::to_string(port()), std::string("null"),
                                    std::string("https://127.0.0.1:") + std::to_string(port())}) {
    WsClient c(port(), ws_target(), "", origin);
    EXPECT_FALSE(c.ok()) << origin;
    EXPECT_EQ(c.response_status(), 403u) << origin;
    EXPECT_NE(c.response_body().find("may not open this session"), std::string::npos) << c.response_body();
  }
  WsClient same(port(), ws_target(), "", own);
  EXPECT_TRUE(same.ok()) << same.error();
  WsClient program(port(), ws_target());
  EXPECT_TRUE(program.ok()) << program.error();
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 2; }));
}

// The UI files are read when the server starts: a folder replaced by a symlink to
// secrets afterwards, or a file rewritten, changes nothing that is served.
TEST_F(WebServerTest, UiFilesAreReadOnceAtStart) {
  start();
  fs::remove_all(ui_ / "sub");
  fs::create_directory_symlink(root_ / "outside", ui_ / "sub");
  fs::copy_file(root_ / "secret.txt", ui_ / "live.js", fs::copy_options::overwrite_existing);
  const Reply icon = request(port(), "/sub/icon.svg?token=" + kToken);
  EXPECT_EQ(icon.status, 200u);
  EXPECT_EQ(icon.body, "<svg/>");
  const Reply secret = request(port(), "/sub/secret.txt?token=" + kToken);
  EXPECT_EQ(secret.status, 404u);
  const Reply live = request(port(), "/live.js?token=" + kToken);
  EXPECT_EQ(live.body, "console.log('live');");
}

TEST_F(WebServerTest, SlowClientLosesOldFramesNeverTextAndDoesNotStallOthers) {
  WebServer& server = start();
  WsClient slow(port(), ws_target());
  WsClient quick(port(), ws_target());
  ASSERT_TRUE(slow.ok() && quick.ok());
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 2; }));

  constexpr int kFrames = 60;
  const std::string frame(1u << 20, 'f');
  for (int i = 0; i < kFrames; ++i) {
    server.broadcast(frame, true);
    server.broadcast("t" + std::to_string(i));
  }
  server.broadcast("end");
  // The quick one reads everything while the slow one reads nothing yet.
  int quick_frames = 0, quick_texts = 0;
  for (;;) {
    const auto m = quick.read();
    ASSERT_EQ(m.error, "");
    if (m.data == "end") break;
    (m.binary ? quick_frames : quick_texts)++;
  }
  EXPECT_EQ(quick_texts, kFrames);

  std::this_thread::sleep_for(200ms);
  int frames = 0;
  std::vector<std::string> texts;
  for (;;) {
    const auto m = slow.read();
    ASSERT_EQ(m.error, "");
    if (m.data == "end") break;
    if (m.binary)
      ++frames;
    else
      texts.push_back(m.data);
  }
  ASSERT_EQ(texts.size(), static_cast<std::size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) EXPECT_EQ(texts[static_cast<std::size_t>(i)], "t" + std::to_string(i));
  EXPECT_LT(frames, kFrames);  // some frames were dropped for it
  EXPECT_GT(frames, 0);
}

TEST_F(WebServerTest, ClientGoingAwayIsReported) {
  start();
  {
    WsClient a(port(), ws_target());
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 1; }));
  }
  EXPECT_TRUE(events_.wait([&] { return events_.closed.size() == 1; }));
  server_->send(1, "gone");  // ignored
  server_->broadcast("nobody");
}

TEST_F(WebServerTest, PortZeroGivesARealPort) {
  start();
  EXPECT_NE(port(), 0);
  EXPECT_EQ(request(port(), "/" + kToken + "/").status, 200u);
}

TEST_F(WebServerTest, PortInUseThrowsNamingIt) {
  start();
  WebServerOptions options;
  options.token = kToken;
  options.ui_dir = ui_;
  options.port = port();
  try {
    WebServer second(options, {});
    FAIL() << "bound a port in use";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("127.0.0.1:" + std::to_string(port())), std::string::npos) << what;
  }
}

TEST_F(WebServerTest, BadAddressThrowsNamingIt) {
  WebServerOptions options;
  options.token = kToken;
  options.ui_dir = ui_;
  options.address = "not-an-address";
  try {
    WebServer server(options, {});
    FAIL() << "bound a bad address";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not-an-address"), std::string::npos) << e.what();
  }
}

TEST_F(WebServerTest, MissingUiDirThrowsNamingIt) {
  WebServerOptions options;
  options.token = kToken;
  options.ui_dir = root_ / "no-such-folder";
  try {
    WebServer server(options, {});
    FAIL() << "accepted a missing UI folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
}

TEST_F(WebServerTest, StopWithClientsConnectedIsPromptAndIdempotent) {
  WebServer& server = start();
  WsClient a(port(), ws_target());
  WsClient b(port(), ws_target());
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(events_.wait([&] { return events_.opened.size() == 2; }));
  // And an idle, half-sent HTTP request.
  const IdleConnection idle(port(), "GET / HTTP/1.1\r\nHost: x\r\n");
  server.broadcast(std::string(4u << 20, 'f'), true);  // a write in flight, unread

  const auto begin = std::chrono::steady_clock::now();
  server.stop();
  const auto took = std::chrono::steady_clock::now() - begin;
  EXPECT_LT(took, 2s);
  server.stop();
  server.broadcast("after stop");
  server.send(1, "after stop");
  std::lock_guard lock(events_.mutex);
  EXPECT_EQ(events_.closed.size(), 2u);
}

TEST_F(WebServerTest, StopWithoutStart) {
  WebServerOptions options;
  options.token = kToken;
  options.ui_dir = ui_;
  WebServer server(options, {});
  server.broadcast("queued before start");
  server.stop();
  server.stop();
}

TEST(RandomToken, Is32LowercaseHexDigitsAndFresh) {
  std::set<std::string> seen;
  for (int i = 0; i < 20; ++i) {
    const std::string t = irl::live::random_token();
    ASSERT_EQ(t.size(), 32u);
    for (const char c : t) EXPECT_TRUE((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')) << t;
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 20u);
}

}  // namespace
