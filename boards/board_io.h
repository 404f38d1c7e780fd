// Opens what a board profile names: the display (a mapped region or /dev/fbN) and the GPIO lines
// (the simulator's VCD for chip "sim", libgpiod otherwise).
#pragma once

#include <memory>
#include <string>

#include "boards/board_profile.h"
#include "boards/firmware_loop.h"
#include "platform/vcd.h"

namespace spectrast::boards {

struct BoardDevices {
  std::unique_ptr<platform::Display> display;
  std::unique_ptr<platform::GpioOutput> frame_start, frame_done;
  std::unique_ptr<platform::GpioInput> tearing_effect;
  BoardIo io(int te_timeout_ms) const {
    return {display.get(), frame_start.get(), frame_done.get(), tearing_effect.get(),
            te_timeout_ms};
  }
};

// Each returns "" or the first error (naming the device or line and the profile's role for it).
// `mapped_path` is the file a mapped display without a device uses; `vcd` records the simulated
// lines.
std::string open_board_display(const BoardProfile& board, const std::string& mapped_path,
                               std::unique_ptr<platform::Display>* out);
std::string open_board_lines(const BoardProfile& board, platform::VcdRecorder& vcd,
                             BoardDevices* out);
std::string open_board_devices(const BoardProfile& board, platform::VcdRecorder& vcd,
                               const std::string& mapped_path, BoardDevices* out);

}  // namespace spectrast::boards
