// DepthCamera::open through OpenNI2 (depth_camera.h). Untested with a real device: the
// tests open OpenNI2's own "Dummy" device (a driver Debian's libopenni2-0 ships, whose
// depth stream has no person in it) and play depth recordings through the same tracker.
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <OpenNI.h>
#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "live/depth_camera.h"

namespace irl::live {

namespace {

// PrimeSense's PS1080 (Kinect, Xtion, Carmine) fields of view, for a device that
// reports none (OpenNI2's Dummy device reports 0).
constexpr double kNominalHorizontalFov = 58.0 * M_PI / 180, kNominalVerticalFov = 45.0 * M_PI / 180;

/// OpenNI2's last error on one line (it comes with tabs and newlines).
std::string reason() {
  std::string out;
  for (const char* c = openni::OpenNI::getExtendedError(); *c; ++c) {
    const bool space = *c == ' ' || *c == '\t' || *c == '\n' || *c == '\r';
    if (!space)
      out += *c;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out.empty() ? std::string("no reason given") : out;
}

class OpenNiCamera final : public DepthCamera {
 public:
  explicit OpenNiCamera(const std::string& uri) : uri_(uri) {
    // Initialised once per process and never shut down: OpenNI2 2.2's shutdown unloads
    // drivers whose threads may still run (the Dummy driver's do: a crash at exit).
    static std::once_flag once;
    static openni::Status initialised = openni::STATUS_ERROR;
    static std::string initialise_error;
    std::call_once(once, [] {
      initialised = openni::OpenNI::initialize();
      if (initialised != openni::STATUS_OK) initialise_error = reason();
    });
    if (initialised != openni::STATUS_OK)
      fail(fmt::format("OpenNI2 did not start: {}", initialise_error));
    if (device_.open(uri == "any" ? openni::ANY_DEVICE : uri.c_str()) != openni::STATUS_OK)
      fail(fmt::format("no such device ({})", reason()));
    if (!device_.hasSensor(openni::SENSOR_DEPTH)) fail("the device has no depth sensor");
    if (stream_.create(device_, openni::SENSOR_DEPTH) != openni::STATUS_OK)
      fail(fmt::format("no depth stream ({})", reason()));
    choose_mode();
    // Not mirrored: x to the right as seen from the sensor. A device that cannot turn
    // mirroring off has its frames flipped back here.
    stream_.setMirroringEnabled(false);
    flip_ = stream_.getMirroringEnabled();
    double h = stream_.getHorizontalFieldOfView(), v = stream_.getVerticalFieldOfView();
    if (!(h > 0 && h < M_PI && v > 0 && v < M_PI)) {
      h = kNominalHorizontalFov, v = kNominalVerticalFov;
      nominal_ = true;
    }
    const openni::VideoMode mode = stream_.getVideoMode();
    width_ = mode.getResolutionX(), height_ = mode.getResolutionY(), fps_ = mode.getFps();
    k_.fx = width_ / 2.0 / std::tan(h / 2);
    k_.fy = height_ / 2.0 / std::tan(v / 2);
    k_.cx = (width_ - 1) / 2.0;
    k_.cy = (height_ - 1) / 2.0;
    if (stream_.start() != openni::STATUS_OK)
      fail(fmt::format("the depth stream did not start ({})", reason()));
    const openni::DeviceInfo& info = device_.getDeviceInfo();
    std::string device = fmt::format("{} {}", info.getVendor(), info.getName());
    while (!device.empty() && device.back() == ' ') device.pop_back();
    name_ = fmt::format("{} ({}) {}x{} at {} fps{}{}", device, uri_, width_, height_, fps_,
                        nominal_ ? ", nominal field of view" : "",
                        flip_ ? ", mirrored by the device and flipped back" : "");
  }

  // Stops the stream and keeps OpenNI2's objects (see handles()).
  ~OpenNiCamera() override { stream_.stop(); }

  const CameraIntrinsics& intrinsics() const override { return k_; }
  std::string description() const override { return name_; }

  bool read(cv::Mat& frame, int timeout_ms) override {
    openni::VideoStream* streams[] = {&stream_};
    int ready = -1;
    if (openni::OpenNI::waitForAnyStream(streams, 1, &ready, timeout_ms) != openni::STATUS_OK)
      return false;
    openni::VideoFrameRef f;
    if (stream_.readFrame(&f) != openni::STATUS_OK || !f.isValid()) return false;
    const cv::Mat view(f.getHeight(), f.getWidth(), CV_16UC1, const_cast<void*>(f.getData()),
                       static_cast<std::size_t>(f.getStrideInBytes()));
    if (flip_)
      cv::flip(view, frame, 1);
    else
      view.copyTo(frame);
    return true;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(fmt::format("depth camera '{}': {}", uri_, why));
  }

  // 320x240 in millimetres, 30 fps if offered (the tracker's tested size); else the
  // smallest millimetre mode.
  void choose_mode() {
    const auto& modes = stream_.getSensorInfo().getSupportedVideoModes();
    int best = -1;
    auto score = [&](int i) {
      const openni::VideoMode& m = modes[i];
      return std::abs(m.getResolutionX() - 320) + std::abs(m.getResolutionY() - 240) +
             std::abs(m.getFps() - 30);
    };
    for (int i = 0; i < modes.getSize(); ++i)
      if (modes[i].getPixelFormat() == openni::PIXEL_FORMAT_DEPTH_1_MM &&
          (best < 0 || score(i) < score(best)))
        best = i;
    if (best < 0) fail("the depth stream has no mode in millimetres");
    const openni::VideoMode now = stream_.getVideoMode();
    const openni::VideoMode& want = modes[best];
    if (now.getResolutionX() == want.getResolutionX() &&
        now.getResolutionY() == want.getResolutionY() && now.getFps() == want.getFps() &&
        now.getPixelFormat() == want.getPixelFormat())
      return;  // already (OpenNI2's Dummy device refuses to be set at all)
    if (stream_.setVideoMode(want) != openni::STATUS_OK &&
        stream_.getVideoMode().getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM)
      fail(fmt::format("the depth stream refused a mode in millimetres ({})", reason()));
  }

  struct Handles {
    openni::Device device;
    openni::VideoStream stream;
  };
  /// A device and its stream that live until the process exits: OpenNI2 2.2's Dummy
  /// driver goes on running its stream's thread after the stream is stopped, and a
  /// destroyed stream (or a closed device, or OpenNI::shutdown) makes that thread crash
  /// (seen under AddressSanitizer, at exit). irl opens one camera per process; the
  /// handles stay reachable, so they are no leak.
  static Handles& handles() {
    static auto* kept = new std::vector<std::unique_ptr<Handles>>;
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    return *kept->emplace_back(std::make_unique<Handles>());
  }

  std::string uri_, name_;
  Handles& handles_ = handles();
  openni::Device& device_ = handles_.device;
  openni::VideoStream& stream_ = handles_.stream;
  CameraIntrinsics k_;
  int width_ = 0, height_ = 0, fps_ = 0;
  bool flip_ = false, nominal_ = false;
};

}  // namespace

std::unique_ptr<DepthCamera> DepthCamera::open(const std::string& uri) {
  return std::make_unique<OpenNiCamera>(uri);
}

}  // namespace irl::live
