// A display the firmware loop draws into: a linear buffer of `stride` bytes per row in a pixel
// format, shown by present(). Implementations: a memory-mapped file or device region
// (MappedDisplay, the simulator's headless display), a Linux framebuffer (fbdev_display.h), an
// SDL2 window (SdlDisplay).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "platform/pixel_format.h"

namespace spectrast::platform {

struct DisplayGeometry {
  int32_t width = 0, height = 0;
  int32_t stride = 0;  // bytes per row, >= width * bytes per pixel
  PixelLayout layout = kLayoutRgb565;
};

class Display {
 public:
  virtual ~Display() = default;
  const DisplayGeometry& geometry() const { return geometry_; }
  virtual uint8_t* pixels() = 0;  // the buffer to draw the next frame into
  // Shows the frame; "" or an error.
  virtual std::string present() = 0;
  // What the display is, for a status line: size, layout, stride (and how frames reach it).
  virtual std::string describe() const {
    return std::to_string(geometry_.width) + "x" + std::to_string(geometry_.height) + " " +
           platform::describe(geometry_.layout) + ", stride " + std::to_string(geometry_.stride);
  }

 protected:
  DisplayGeometry geometry_;
};

// A file (or device) of stride * height bytes mapped shared: what a panel's buffer or the
// simulator's headless display is. create: make or resize a regular file.
std::unique_ptr<Display> open_mapped_display(const std::string& path, const DisplayGeometry& g,
                                             bool create, std::string* error);

// An SDL2 window showing the buffer; nullptr (and why) when no video device is available.
std::unique_ptr<Display> open_sdl_display(const DisplayGeometry& g, const std::string& title,
                                          std::string* error);

}  // namespace spectrast::platform
