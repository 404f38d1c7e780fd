#include "platform/fbdev_display.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>

namespace spectrast::platform {
namespace {

class LinuxFbDevice : public FbDevice {
 public:
  LinuxFbDevice(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  ~LinuxFbDevice() override { close(fd_); }
  const std::string& path() const override { return path_; }
  int get_var(fb_var_screeninfo* var) override { return call(FBIOGET_VSCREENINFO, var); }
  int get_fix(fb_fix_screeninfo* fix) override { return call(FBIOGET_FSCREENINFO, fix); }
  int pan(const fb_var_screeninfo& var) override {
    fb_var_screeninfo v = var;
    return call(FBIOPAN_DISPLAY, &v);
  }
  int wait_for_vsync() override {
    uint32_t crtc = 0;
    return call(FBIO_WAITFORVSYNC, &crtc);
  }
  uint8_t* map(size_t bytes, int* error) override {
    void* m = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
    *error = m == MAP_FAILED ? errno : 0;
    return m == MAP_FAILED ? nullptr : static_cast<uint8_t*>(m);
  }
  void unmap(uint8_t* memory, size_t bytes) override { munmap(memory, bytes); }

 private:
  template <typename T>
  int call(unsigned long request, T* arg) {
    int r;
    do r = ioctl(fd_, request, arg);
    while (r < 0 && errno == EINTR);
    return r < 0 ? errno : 0;
  }
  std::string path_;
  int fd_;
};

std::string errno_text(int e) {
  return std::strerror(e);
}

}  // namespace

std::shared_ptr<FbDevice> open_fb_device(const std::string& path, std::string* error) {
  const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd >= 0) return std::make_shared<LinuxFbDevice>(path, fd);
  const int e = errno;
  *error = path + ": cannot open framebuffer: " + errno_text(e);
  if (e == ENOENT || e == ENODEV || e == ENXIO)
    *error +=
        " (is a framebuffer driver loaded? `ls /dev/fb*` lists the devices; without one, "
        "run the desktop simulator, spectrast-sim --headless)";
  else if (e == EACCES || e == EPERM)
    *error += " (run as root or add the user to the `video` group)";
  return nullptr;
}

const char* to_string(VsyncState s) {
  switch (s) {
    case VsyncState::kUnused:
      return "not used";
    case VsyncState::kWorking:
      return "FBIO_WAITFORVSYNC";
    case VsyncState::kUnsupported:
      return "not offered by the driver";
    case VsyncState::kTimedOut:
      return "timed out, no longer waited on";
  }
  return "?";
}

std::string layout_from_var(const fb_var_screeninfo& var, PixelLayout* out) {
  if (var.grayscale != 0) return "grayscale framebuffers are not supported";
  for (const fb_bitfield* f : {&var.red, &var.green, &var.blue}) {
    if (f->msb_right != 0) return "bitfields with msb_right are not supported";
    if (f->offset > 31 || f->length > 32) return "a bitfield lies outside 32 bits";
  }
  PixelLayout l;
  l.bits_per_pixel = uint8_t(var.bits_per_pixel > 255 ? 0 : var.bits_per_pixel);
  l.red = {uint8_t(var.red.offset), uint8_t(var.red.length)};
  l.green = {uint8_t(var.green.offset), uint8_t(var.green.length)};
  l.blue = {uint8_t(var.blue.offset), uint8_t(var.blue.length)};
  if (const char* why = layout_problem(l)) {
    return std::to_string(var.bits_per_pixel) + " bpp with R " + std::to_string(var.red.offset) +
           ":" + std::to_string(var.red.length) + " G " + std::to_string(var.green.offset) + ":" +
           std::to_string(var.green.length) + " B " + std::to_string(var.blue.offset) + ":" +
           std::to_string(var.blue.length) + ": " + why;
  }
  *out = l;
  return {};
}

// FBIO_WAITFORVSYNC has no timeout of its own, and a driver may never return from it; the ioctl
// runs on this thread so present() can stop waiting. The state is shared with the thread, which
// outlives the display when it is stuck in the driver.
struct FbdevDisplay::VsyncWaiter {
  std::shared_ptr<FbDevice> device;
  std::mutex mutex;
  std::condition_variable changed;
  uint64_t requested = 0, completed = 0;
  int result = 0;
  bool stop = false;
  VsyncState state = VsyncState::kWorking;
  std::string failure;
  std::thread thread;

  static void run(std::shared_ptr<VsyncWaiter> w) {
    std::unique_lock lock(w->mutex);
    for (;;) {
      w->changed.wait(lock, [&] { return w->stop || w->requested > w->completed; });
      if (w->stop) return;
      const uint64_t ticket = w->requested;
      lock.unlock();
      const int r = w->device->wait_for_vsync();
      lock.lock();
      w->result = r;
      w->completed = ticket;
      w->changed.notify_all();
    }
  }
};

FbdevDisplay::~FbdevDisplay() {
  if (vsync_) {
    std::unique_lock lock(vsync_->mutex);
    vsync_->stop = true;
    vsync_->changed.notify_all();
    const bool idle = vsync_->completed == vsync_->requested;
    lock.unlock();
    // A thread still inside the driver's ioctl cannot be joined; it owns the shared state and
    // ends when the driver returns.
    if (idle)
      vsync_->thread.join();
    else
      vsync_->thread.detach();
  }
  if (map_ != nullptr) device_->unmap(map_, map_bytes_);
}

uint8_t* FbdevDisplay::pixels() {
  if (!double_buffered_) return shadow_.get();
  return map_ + size_t(1 - shown_) * frame_bytes_;
}

VsyncState FbdevDisplay::vsync() const {
  if (!vsync_) return VsyncState::kUnused;
  std::lock_guard lock(vsync_->mutex);
  return vsync_->state;
}

void FbdevDisplay::wait_vsync() {
  if (!vsync_) return;
  std::unique_lock lock(vsync_->mutex);
  if (vsync_->state != VsyncState::kWorking) return;
  const uint64_t ticket = ++vsync_->requested;
  vsync_->changed.notify_all();
  if (!vsync_->changed.wait_for(lock, options_.vsync_timeout,
                                [&] { return vsync_->completed >= ticket; })) {
    vsync_->state = VsyncState::kTimedOut;
    vsync_->failure = "FBIO_WAITFORVSYNC did not return within " +
                      std::to_string(options_.vsync_timeout.count()) + " ms";
    return;
  }
  if (vsync_->result != 0) {
    vsync_->state = VsyncState::kUnsupported;
    vsync_->failure = "FBIO_WAITFORVSYNC: " + errno_text(vsync_->result);
  }
}

std::string FbdevDisplay::present() {
  if (double_buffered_) {
    const int back = 1 - shown_;
    fb_var_screeninfo v = var_;
    v.xoffset = 0;
    v.yoffset = uint32_t(back) * var_.yres;
    if (const int e = device_->pan(v); e != 0) {
      return device_->path() + ": FBIOPAN_DISPLAY to yoffset " + std::to_string(v.yoffset) + ": " +
             errno_text(e);
    }
    shown_ = back;
    wait_vsync();  // the flip lands at vertical blank; draw on only after it
    return {};
  }
  wait_vsync();
  std::memcpy(map_, shadow_.get(), frame_bytes_);
  return {};
}

std::string FbdevDisplay::describe() const {
  std::string s = device_->path() + " " + std::to_string(geometry_.width) + "x" +
                  std::to_string(geometry_.height) + " " + platform::describe(geometry_.layout) +
                  ", line_length " + std::to_string(geometry_.stride) + ", " +
                  (double_buffered_ ? "two buffers (panning)" : "one buffer (drawn off screen)") +
                  ", vsync " + to_string(vsync());
  if (vsync_) {
    std::lock_guard lock(vsync_->mutex);
    if (!vsync_->failure.empty()) s += " (" + vsync_->failure + ")";
  }
  return s;
}

std::unique_ptr<FbdevDisplay> open_fbdev_display(std::shared_ptr<FbDevice> device,
                                                 const FbdevOptions& options, std::string* error) {
  const std::string& path = device->path();
  fb_var_screeninfo var{};
  fb_fix_screeninfo fix{};
  if (const int e = device->get_var(&var); e != 0) {
    *error = path + ": FBIOGET_VSCREENINFO: " + errno_text(e) + " (is it a framebuffer device?)";
    return nullptr;
  }
  if (const int e = device->get_fix(&fix); e != 0) {
    *error = path + ": FBIOGET_FSCREENINFO: " + errno_text(e);
    return nullptr;
  }
  if (fix.type != FB_TYPE_PACKED_PIXELS ||
      (fix.visual != FB_VISUAL_TRUECOLOR && fix.visual != FB_VISUAL_DIRECTCOLOR)) {
    *error = path + ": type " + std::to_string(fix.type) + " visual " + std::to_string(fix.visual) +
             ": expected packed true-colour pixels";
    return nullptr;
  }
  PixelLayout layout;
  if (std::string why = layout_from_var(var, &layout); !why.empty()) {
    *error = path + ": " + why;
    return nullptr;
  }
  if (var.xres == 0 || var.yres == 0 || var.xres > 16384 || var.yres > 16384) {
    *error = path + ": " + std::to_string(var.xres) + "x" + std::to_string(var.yres) +
             ": expected 1 to 16384 pixels each way";
    return nullptr;
  }
  const uint32_t min_line = var.xres * uint32_t(layout.bytes_per_pixel());
  const uint32_t line = fix.line_length != 0 ? fix.line_length : min_line;
  if (line < min_line) {
    *error = path + ": line_length " + std::to_string(line) + " is shorter than a row (" +
             std::to_string(min_line) + " bytes)";
    return nullptr;
  }
  const size_t frame = size_t(line) * var.yres;
  if (fix.smem_len < frame) {
    *error = path + ": " + std::to_string(fix.smem_len) + " bytes of memory cannot hold one " +
             std::to_string(frame) + "-byte frame";
    return nullptr;
  }
  std::unique_ptr<FbdevDisplay> d(new FbdevDisplay());
  d->device_ = device;
  d->options_ = options;
  d->var_ = var;
  d->frame_bytes_ = frame;
  d->geometry_ = {int32_t(var.xres), int32_t(var.yres), int32_t(line), layout};
  // Two buffers need the second frame in memory and vertical panning by whole frames.
  const bool can_pan = var.yres_virtual >= 2 * var.yres && fix.ypanstep != 0 &&
                       var.yres % fix.ypanstep == 0 && fix.smem_len >= 2 * frame;
  bool double_buffered = false;
  if (options.double_buffer && can_pan) {
    fb_var_screeninfo first = var;
    first.xoffset = first.yoffset = 0;
    double_buffered = device->pan(first) == 0;  // a driver may still refuse: then one buffer
  }
  d->map_bytes_ = frame * (double_buffered ? 2 : 1);
  int e = 0;
  d->map_ = device->map(d->map_bytes_, &e);
  if (d->map_ == nullptr) {
    *error = path + ": cannot map " + std::to_string(d->map_bytes_) + " bytes: " + errno_text(e);
    return nullptr;
  }
  d->double_buffered_ = double_buffered;
  // Both buffers start black, so a frame smaller than the screen shows on black.
  if (double_buffered)
    std::memset(d->map_, 0, d->map_bytes_);
  else
    d->shadow_ = std::make_unique<uint8_t[]>(frame);  // zeroed
  if (options.wait_vsync) {
    d->vsync_ = std::make_shared<FbdevDisplay::VsyncWaiter>();
    d->vsync_->device = device;
    d->vsync_->thread = std::thread(FbdevDisplay::VsyncWaiter::run, d->vsync_);
  }
  return d;
}

}  // namespace spectrast::platform
