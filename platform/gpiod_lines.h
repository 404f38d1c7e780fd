// GPIO lines through libgpiod's v1 API (Debian 12 ships 1.6): outputs for frame start and frame
// done, a rising-edge input for a panel's tearing-effect (or vsync) signal. Every failure names
// the role and the line: a missing chip (with the chips that exist), an unknown line name, an
// offset past the chip's end, a line another consumer holds, a line that cannot take the
// direction asked for.
#pragma once

#include <memory>
#include <string>

#include "platform/gpio.h"
#include "platform/gpio_line.h"

namespace spectrast::platform {

// role: what the line is for ("frame_done"), for messages. consumer: the label the kernel shows
// for the request (gpioinfo). nullptr and the error when the line cannot be had.
std::unique_ptr<GpioOutput> open_gpiod_output(const GpioLineRef& line, const std::string& role,
                                              const std::string& consumer, std::string* error);
std::unique_ptr<GpioInput> open_gpiod_rising_edge_input(const GpioLineRef& line,
                                                        const std::string& role,
                                                        const std::string& consumer,
                                                        std::string* error);

}  // namespace spectrast::platform
