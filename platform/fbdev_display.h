// A Linux framebuffer (/dev/fbN) as a Display. The layout comes from the driver
// (FBIOGET_VSCREENINFO bitfields, FBIOGET_FSCREENINFO line_length); frames flip between two
// buffers by panning (FBIOPAN_DISPLAY) when yres_virtual holds two, otherwise they are drawn off
// screen and copied in; present() waits for vertical blank (FBIO_WAITFORVSYNC) when the driver
// offers it, never longer than the timeout.
#pragma once

#include <linux/fb.h>

#include <chrono>
#include <memory>
#include <string>

#include "platform/display.h"

namespace spectrast::platform {

// The driver as the display uses it: the real ioctls and mmap on a device node, or a fake in tests.
// Calls return 0 or an errno value.
class FbDevice {
 public:
  virtual ~FbDevice() = default;
  virtual const std::string& path() const = 0;
  virtual int get_var(fb_var_screeninfo* var) = 0;
  virtual int get_fix(fb_fix_screeninfo* fix) = 0;
  virtual int pan(const fb_var_screeninfo& var) = 0;
  virtual int wait_for_vsync() = 0;  // may block for as long as the driver likes
  virtual uint8_t* map(size_t bytes, int* error) = 0;
  virtual void unmap(uint8_t* memory, size_t bytes) = 0;
};

// Opens /dev/fbN read-write; nullptr and why (with what to try) when it cannot.
std::shared_ptr<FbDevice> open_fb_device(const std::string& path, std::string* error);

struct FbdevOptions {
  bool double_buffer = true;  // pan between two buffers when the driver allows it
  bool wait_vsync = true;
  std::chrono::milliseconds vsync_timeout{100};
};

enum class VsyncState {
  kUnused,       // not asked for
  kWorking,      // FBIO_WAITFORVSYNC returns in time
  kUnsupported,  // the driver refused it (ENOTTY, EINVAL, ...): frames are not synchronised
  kTimedOut,     // it did not return within the timeout: no longer waited on
};
const char* to_string(VsyncState s);

class FbdevDisplay : public Display {
 public:
  ~FbdevDisplay() override;
  uint8_t* pixels() override;
  std::string present() override;

  bool double_buffered() const { return double_buffered_; }
  int shown_buffer() const { return shown_; }  // 0 or 1 (always 0 when single-buffered)
  VsyncState vsync() const;
  const fb_var_screeninfo& var() const { return var_; }
  std::string describe() const override;

 private:
  friend std::unique_ptr<FbdevDisplay> open_fbdev_display(std::shared_ptr<FbDevice>,
                                                          const FbdevOptions&, std::string*);
  struct VsyncWaiter;
  FbdevDisplay() = default;
  void wait_vsync();

  std::shared_ptr<FbDevice> device_;
  FbdevOptions options_;
  fb_var_screeninfo var_{};
  uint8_t* map_ = nullptr;
  size_t map_bytes_ = 0, frame_bytes_ = 0;
  bool double_buffered_ = false;
  int shown_ = 0;
  std::unique_ptr<uint8_t[]> shadow_;  // the off-screen frame when single-buffered
  std::shared_ptr<VsyncWaiter> vsync_;
};

// Reads the device's layout and maps its memory. Errors name the device and what it lacked.
std::unique_ptr<FbdevDisplay> open_fbdev_display(std::shared_ptr<FbDevice> device,
                                                 const FbdevOptions& options, std::string* error);

// The PixelLayout of a var screeninfo, or "" and the reason it cannot be used.
std::string layout_from_var(const fb_var_screeninfo& var, PixelLayout* out);

}  // namespace spectrast::platform
