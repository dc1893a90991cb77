// irl live: a person trains one agent through a web page (docs/live.md). The agent
// runs on the main thread; the web server on a thread of its own; a frame thread
// draws the table as irl replay does and sends it to the pages; a signal thread turns
// Ctrl-C or SIGTERM into a clean stop (the session stays resumable either way, also
// after SIGKILL).
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "config/experiment.h"
#include "irl/file_io.h"
#include "config/instantiate.h"
#include "live/depth_camera.h"
#include "live/live_session.h"
#include "live/signal_watch.h"
#include "live/tls_certificate.h"
#include "live/web_server.h"
#include "config/stage_inputs.h"
#include "cli/commands.h"
#include "cli/frames.h"

namespace irl::cli {

namespace fs = std::filesystem;

namespace {

/// --bind's text as an address to listen on: `localhost` is 127.0.0.1, and an IPv6
/// address may come in brackets, as in a URL ([::1]).
std::string listen_address(std::string text) {
  if (text == "localhost") return "127.0.0.1";
  if (text.size() > 2 && text.front() == '[' && text.back() == ']') return text.substr(1, text.size() - 2);
  return text;
}

/// The page's host in its URL for a listen address: IPv6 in brackets; every IPv4 or
/// IPv6 address (0.0.0.0, ::) as the loopback one.
std::string url_host(const std::string& address) {
  if (address == "0.0.0.0") return "127.0.0.1";
  if (address == "::") return "[::1]";
  return address.find(':') != std::string::npos ? "[" + address + "]" : address;
}

/// Whether a listen address is loopback only (127.0.0.0/8, ::1): then the page is served
/// over HTTP (browsers count http://127.0.0.1 as a secure origin), otherwise over HTTPS.
bool loopback(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1";
}

/// The TLS identity for a page served to other machines: --cert and --key, or a
/// self-signed certificate made now for the listen address and the loopback names.
std::optional<live::TlsCertificate> tls_identity(const Args& args, const std::string& address) {
  const auto cert = args.flag("cert"), key = args.flag("key");
  if (cert.has_value() != key.has_value())
    throw InputError("--cert and --key go together: the certificate (PEM) and its private key");
  try {
    if (cert) return live::read_certificate(*cert, *key);
    if (loopback(address)) return std::nullopt;
    std::vector<std::string> hosts = {"localhost", "127.0.0.1", "::1"};
    if (address != "0.0.0.0" && address != "::") hosts.insert(hosts.begin(), address);
    return live::self_signed_certificate(hosts);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

constexpr const char* kUsage =
    "usage: irl live FILE [key.path=value ...] [--port N] [--bind ADDR] [--cert FILE --key FILE]\n"
    "                [--results DIR]\n"
    "                [--resume SESSION] [--point ID] [--ui DIR] [--exit-when-done] [--headless]\n"
    "                [--sensor FILE|FOLDER | --depth-camera URI]\n"
    "\n"
    "Runs agent 0 of the experiment's point in real time and serves a page on which a\n"
    "person advises it by keys, voice and gestures (feedback.delivery: live; docs/live.md,\n"
    "docs/gestures.md).\n"
    "  --port N          port to listen on (default 8018; 0: any free port)\n"
    "  --bind ADDR       address to listen on: 127.0.0.1 (the default), localhost, an\n"
    "                    IPv6 address such as [::1]; anything but loopback is reachable\n"
    "                    from other machines: a warning is printed, and the page is\n"
    "                    served over HTTPS (browsers give the microphone and camera only\n"
    "                    to secure pages) with a self-signed certificate made at start,\n"
    "                    whose SHA-256 fingerprint is printed\n"
    "  --cert FILE --key FILE  serve HTTPS with this certificate (PEM, a chain may\n"
    "                    follow it) and private key (PEM, no passphrase), on any address\n"
    "  --results DIR     results root: the session goes to DIR/live/<date-time>/\n"
    "  --resume SESSION  continue the session in folder SESSION from its log\n"
    "  --point ID        the point (default the first)\n"
    "  --ui DIR          the page's folder (default: the source tree's web/)\n"
    "  --exit-when-done  stop when the episodes are run (default: keep serving)\n"
    "  --headless        start the agent at once (default: when the first page connects)\n"
    "  --sensor FILE     play a skeleton CSV (the gesture banks' format) as the camera,\n"
    "                    once, when the agent starts (needs a modality of source camera)\n"
    "  --sensor FOLDER   the same with a depth recording (depth PNGs and intrinsics.yaml),\n"
    "                    through the depth hand tracker\n"
    "  --depth-camera URI  an OpenNI2 depth camera as the camera (URI 'any': the first\n"
    "                    found), through the depth hand tracker; untested with a device\n"
    "The first line printed is the page's address with its session token.\n";

/// What --sensor or --depth-camera make the camera, or nothing; everything that can be
/// refused (a file the readers refuse, no device, no camera modality, a camera
/// recogniser that takes no live input) is refused here, before a session folder is made.
live::LiveSession::CameraSource camera_source(const Args& args, const Point& point) {
  const auto sensor = args.flag("sensor");
  const auto device = args.flag("depth-camera");
  const char* option = sensor ? "--sensor" : "--depth-camera";
  if (sensor && device) throw InputError("--sensor and --depth-camera: one camera at a time");
  const auto& ms = point.feedback.modalities;
  const auto modality =
      std::find_if(ms.begin(), ms.end(), [](const Modality& m) { return m.source == "camera"; });
  if (modality == ms.end()) {
    if (sensor || device)
      throw InputError(
          fmt::format("{}: point '{}' has no modality of source camera", option, point.id));
    return {};
  }
  // The camera modality's recogniser takes the camera's chunks and reads a recording as
  // a live source gives it: an instance of its own, untrained (the session trains the
  // one that recognises).
  const auto recognizer = instantiate<Recognizer>(modality->recognizer, nullptr, point.seed);
  if (!recognizer->stream())
    throw InputError(fmt::format(
        "{}: feedback.modalities.{}.recognizer: '{}' takes no live input (it offers no "
        "stream, irl/stream.h), so it cannot be the camera's",
        modality->origin.file, modality->name, modality->recognizer.descriptor().name));
  if (!sensor && !device) return {};
  if (device) {
    std::shared_ptr<live::DepthCamera> camera;
    try {
      camera = live::DepthCamera::open(*device);
    } catch (const std::runtime_error& e) {
      throw InputError(fmt::format("--depth-camera: {}", e.what()));
    }
    fmt::print(stderr, "[irl] depth camera {}\n", camera->description());
    return [camera](live::LiveGestures& gestures, const std::atomic<bool>& stop) {
      live::stream_depth_camera(*camera, gestures, stop, stderr);
    };
  }
  // The recording as the recogniser replays it (gesture_gwr: a skeleton CSV, or a
  // folder of depth images through its tracker, with standing still before and after).
  std::vector<Chunk> chunks;
  try {
    chunks = recognizer->replay(*sensor);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--sensor: {}", e.what()));
  }
  if (chunks.empty()) throw InputError(fmt::format("--sensor: {}: nothing to play", *sensor));
  return [c = std::move(chunks)](live::LiveGestures& gestures, const std::atomic<bool>& stop) {
    gestures.play(c, stop);
  };
}

/// Frames per second of the table view at most.
constexpr double kFramesPerSecond = 25;

fs::path default_ui_dir() {
  for (const fs::path& dir : {fs::path(IRL_SOURCE_DIR) / "web", fs::path("share/irl/web")})
    if (fs::exists(dir / "index.html")) return dir;
  return fs::path(IRL_SOURCE_DIR) / "web";
}

std::string now_folder_name() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &tm);
  return text;
}

/// A new session folder under ROOT/live/, made now (a second one in the same second
/// gets a suffix).
fs::path new_session_dir(const fs::path& root) {
  const fs::path base = root / "live";
  fs::create_directories(base);
  const std::string name = now_folder_name();
  for (int k = 1;; ++k) {
    const fs::path dir = base / (k == 1 ? name : fmt::format("{}-{}", name, k));
    if (fs::create_directory(dir)) return dir;
  }
}

/// Draws the environment's view as JPEG frames for the pages.
class FrameSender final {
 public:
  FrameSender(const live::LiveSession& session, const View& view, live::WebServer& server)
      : session_(session), view_(view), server_(server), thread_([this] { loop(); }) {}
  ~FrameSender() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  /// Frames sent so far.
  long frames() const { return frames_.load(); }

 private:
  void loop() {
    const Environment& env = session_.environment();
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / kFramesPerSecond));
    std::uint64_t shown = ~0ull;
    bool settled = false;
    std::unique_lock lock(mutex_);
    // Ticks on a fixed schedule, so that drawing a frame does not lower the rate.
    auto tick = std::chrono::steady_clock::now();
    for (;;) {
      tick = std::max(tick + period, std::chrono::steady_clock::now() - period);
      if (wake_.wait_until(lock, tick, [&] { return stop_; })) break;
      const live::ShownStep v = session_.view();
      if (v.action < 0) continue;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - v.since).count();
      // A step moves over its share of the pace; a still view is sent once.
      const double t = !v.executed ? 0.0 : v.seconds <= 0 ? 1.0 : std::min(1.0, elapsed / v.seconds);
      if (v.version == shown && settled) continue;
      settled = t >= 1.0 || !v.executed;
      shown = v.version;
      const Verdict verdict = v.failed && t >= 1 ? Verdict::failed
                              : v.final && t >= 1 ? Verdict::final
                                                  : Verdict::none;
      const Motion motion{v.from, v.to, v.action, t, verdict};
      CaptionText caption{
          fmt::format("episode {}   step {}", v.episode, v.step),
          std::string(env.action_name(v.action)) + (v.executed ? "" : "  (about to be taken)"),
          v.advised,
          v.advice_note,
          v.bypasses,
          fmt::format("return {:+.2f}", v.ret),
          ""};
      lock.unlock();
      std::vector<unsigned char> jpeg;
      cv::imencode(".jpg", draw_frame(view_, motion, caption), jpeg,
                   {cv::IMWRITE_JPEG_QUALITY, 80});
      server_.broadcast(std::string(jpeg.begin(), jpeg.end()), true);
      ++frames_;
      lock.lock();
    }
  }

  const live::LiveSession& session_;
  const View& view_;
  live::WebServer& server_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::atomic<long> frames_{0};
  std::thread thread_;
};

}  // namespace

const char* live_usage() { return kUsage; }

int live_command(int argc, char** argv) {
  const Args args =
      parse_args(argc, argv, 2,
                 {"plugin-path", "port", "bind", "results", "resume", "point", "ui", "sensor",
                  "depth-camera", "cert", "key"},
                 {"exit-when-done", "headless"});
  if (args.positional.size() != 1) throw InputError(kUsage);
  const fs::path file = experiment_file(args, "live");
  const Registry registry = load_registry(args);
  Experiment experiment = load_experiment(file, args.overrides, registry);
  bind_results_root(experiment, results_root(args));
  // The flag is named before the point is picked: the reference returned points into
  // `experiment`, not into the flag's temporary (GCC 14's -Wdangling-reference).
  const std::optional<std::string> point_flag = args.flag("point");
  const Point& point = pick_point(experiment, point_flag);
  if (point.feedback.delivery != "live")
    throw InputError(fmt::format(
        "{}: point '{}' has feedback.delivery '{}'; irl live needs 'live' (and modalities "
        "with a source: keys, microphone or camera); see experiments/live.yaml",
        file.string(), point.id, point.feedback.delivery));
  view_of(point.environment, *instantiate<Environment>(point.environment, nullptr, point.seed),
          "irl live");
  const int port = int_flag(args, "port", 0, 65535, 8018, "a port (0: any free one)");
  const std::string address = listen_address(args.flag("bind").value_or("127.0.0.1"));
  const std::optional<live::TlsCertificate> tls = tls_identity(args, address);
  const fs::path ui = args.flag("ui") ? fs::path(*args.flag("ui")) : default_ui_dir();
  if (!fs::exists(ui / "index.html"))
    throw InputError(fmt::format("--ui: {} holds no index.html (the page's folder)", ui.string()));

  // Before any thread starts (a depth camera's driver starts its own when it opens): from
  // here on SIGINT and SIGTERM wait for the signal watch below, a clean stop.
  live::SignalWatch::block();
  live::LiveSession::CameraSource sensor = camera_source(args, point);

  live::SessionOptions options;
  options.wait_for_page = !args.has("headless");
  if (const auto resume = args.flag("resume")) {
    options.dir = *resume;
    options.resume = true;
    if (!fs::is_regular_file(options.dir / "log.jsonl"))
      throw InputError(fmt::format("--resume: {} is no live session (no log.jsonl)", *resume));
  }
  // Everything that can be refused is refused before a session folder is made.
  live::WebServer* server_ptr = nullptr;
  std::unique_ptr<live::LiveSession> session;
  live::WebServerHandler handler;
  handler.on_open = [&](int client) {
    if (session) session->on_open(client);
  };
  handler.on_message = [&](int client, bool binary, std::string_view data) {
    if (session) session->on_message(client, binary, data);
  };
  handler.on_close = [&](int client) {
    if (session) session->on_close(client);
  };
  live::WebServerOptions server_options;
  server_options.address = address;
  server_options.port = static_cast<std::uint16_t>(port);
  server_options.token = live::random_token();
  server_options.ui_dir = ui;
  if (tls) {
    server_options.tls_certificate_pem = tls->certificate_pem;
    server_options.tls_key_pem = tls->key_pem;
  }
  std::unique_ptr<live::WebServer> server;
  try {
    server = std::make_unique<live::WebServer>(server_options, handler);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  server_ptr = server.get();
  if (!options.resume) options.dir = new_session_dir(results_root(args));
  options.name = options.dir.filename().string();
  live::Outbox outbox;
  outbox.text = [server_ptr](int client, std::string json) {
    if (client == 0)
      server_ptr->broadcast(std::move(json));
    else
      server_ptr->send(client, std::move(json));
  };
  try {
    session = std::make_unique<live::LiveSession>(experiment, point, options, outbox);
  } catch (...) {
    if (!options.resume) fs::remove_all(options.dir);
    throw;
  }
  if (sensor) session->play_sensor(std::move(sensor));
  // The public half of a certificate made now, for a person who installs it on a tablet.
  if (tls && !args.flag("cert")) write_file_atomically(options.dir / "certificate.pem", tls->certificate_pem);
  server->start();
  if (!loopback(address))
    fmt::print(stderr,
               "[irl] warning: listening on {}: the page (and the agent) can be reached from "
               "other machines by anyone with the token\n",
               address);
  if (tls && !args.flag("cert"))
    fmt::print(stderr,
               "[irl] HTTPS with a self-signed certificate made now (saved as certificate.pem "
               "in the session folder), SHA-256 fingerprint {}: the browser warns about it; "
               "accept it only if the fingerprint it shows is this one\n",
               tls->sha256);
  fmt::print("irl live: open {}://{}:{}/{}/\n", tls ? "https" : "http", url_host(address), server->port(),
             server_options.token);
  fmt::print("irl live: session {}\n", options.dir.string());
  std::fflush(stdout);

  std::mutex quit_mutex;
  std::condition_variable quit;
  bool signalled = false;
  {
    live::SignalWatch watch([&] {
      {
        std::lock_guard lock(quit_mutex);
        signalled = true;
      }
      quit.notify_all();
      session->stop();
    });
    const std::unique_ptr<View> view =
        view_of(point.environment, session->environment(), "irl live");
    FrameSender frames(*session, *view, *server);
    session->run();
    fmt::print(stderr, "[irl] live: {} episodes in {}\n", session->episodes_done(),
               options.dir.string());
    if (!args.has("exit-when-done")) {
      std::unique_lock lock(quit_mutex);
      quit.wait(lock, [&] { return signalled; });
    }
  }
  server->stop();
  session.reset();
  server.reset();
  if (args.has("depth-camera")) {
    // OpenNI2 2.2's drivers run threads to the end of the process (openni_camera.cpp):
    // the static destructors of a normal exit race with them. Everything is written.
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(0);
  }
  return 0;
}

}  // namespace irl::cli
