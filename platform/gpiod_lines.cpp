#include "platform/gpiod_lines.h"

#include <gpiod.h>

#include <cerrno>
#include <cstring>

namespace spectrast::platform {
namespace {

std::string chips_here() {
  gpiod_chip_iter* it = gpiod_chip_iter_new();
  std::string list;
  if (it != nullptr) {
    gpiod_chip* chip;
    gpiod_foreach_chip(it, chip) {
      list += (list.empty() ? "" : ", ") + std::string(gpiod_chip_name(chip)) + " [" +
              gpiod_chip_label(chip) + ", " + std::to_string(gpiod_chip_num_lines(chip)) +
              " lines]";
    }
    gpiod_chip_iter_free(it);
  }
  return list.empty() ? "this machine has no GPIO chips; the desktop simulator (spectrast-sim) "
                        "records its lines as a VCD instead"
                      : "chips here: " + list + "; `gpioinfo` lists their lines";
}

// A line, the chip handle it came from (closed with it), and whether it is requested.
struct Held {
  gpiod_chip* chip = nullptr;
  gpiod_line* line = nullptr;
  bool requested = false;
  ~Held() {
    if (requested) gpiod_line_release(line);
    if (chip != nullptr) gpiod_chip_close(chip);
  }
};

// Finds the line (not yet requested); false and the error when it does not exist.
bool find_line(const GpioLineRef& ref, const std::string& what, Held* held, std::string* error) {
  if (!ref.chip.empty()) {
    held->chip = gpiod_chip_open_lookup(ref.chip.c_str());
    if (held->chip == nullptr) {
      *error = what + ": no GPIO chip \"" + ref.chip + "\" (" + std::strerror(errno) + "; " +
               chips_here() + ")";
      return false;
    }
  }
  if (!ref.name.empty()) {
    if (held->chip != nullptr) {
      held->line = gpiod_chip_find_line(held->chip, ref.name.c_str());
    } else {
      held->line = gpiod_line_find(ref.name.c_str());
      if (held->line != nullptr) held->chip = gpiod_line_get_chip(held->line);
    }
    if (held->line == nullptr) {
      *error = what + ": no GPIO line is named \"" + ref.name + "\"" +
               (ref.chip.empty() ? " on any chip" : " on " + ref.chip) + " (" + chips_here() + ")";
      return false;
    }
    return true;
  }
  if (held->chip == nullptr) {
    *error = what + ": a line by offset needs its chip";
    return false;
  }
  const unsigned lines = gpiod_chip_num_lines(held->chip);
  if (ref.offset < 0 || unsigned(ref.offset) >= lines) {
    *error = what + ": " + gpiod_chip_name(held->chip) + " has lines 0 to " +
             std::to_string(lines - 1) + ", not " + std::to_string(ref.offset);
    return false;
  }
  held->line = gpiod_chip_get_line(held->chip, unsigned(ref.offset));
  if (held->line == nullptr) {
    *error =
        what + ": cannot read line " + std::to_string(ref.offset) + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

std::string where(const Held& h) {
  return std::string(gpiod_chip_name(h.chip)) + " line " +
         std::to_string(gpiod_line_offset(h.line));
}

// The kernel's word on a failed request, with the holder when the line is taken.
std::string request_failure(const std::string& what, const Held& h, const char* direction) {
  const int e = errno;
  gpiod_line_update(h.line);
  std::string s =
      what + " (" + where(h) + "): cannot request it as " + direction + ": " + std::strerror(e);
  if (gpiod_line_is_used(h.line)) {
    const char* consumer = gpiod_line_consumer(h.line);
    s += std::string(" (busy: held by \"") + (consumer ? consumer : "the kernel") + "\" as " +
         (gpiod_line_direction(h.line) == GPIOD_LINE_DIRECTION_OUTPUT ? "an output" : "an input") +
         ")";
  } else if (e == EINVAL || e == EIO || e == EPERM) {
    s += " (the chip may not support that direction on this line)";
  }
  return s;
}

class GpiodOutput : public GpioOutput {
 public:
  GpiodOutput(std::unique_ptr<Held> h, std::string label)
      : held_(std::move(h)), label_(std::move(label)) {}
  std::string set(bool high) override {
    if (gpiod_line_set_value(held_->line, high ? 1 : 0) == 0) return {};
    return label_ + ": cannot set " + (high ? "high" : "low") + ": " + std::strerror(errno);
  }
  const std::string& name() const override { return label_; }

 private:
  std::unique_ptr<Held> held_;
  std::string label_;
};

class GpiodEdgeInput : public GpioInput {
 public:
  GpiodEdgeInput(std::unique_ptr<Held> h, std::string label)
      : held_(std::move(h)), label_(std::move(label)) {}
  WaitResult wait_rising(std::chrono::milliseconds timeout, std::string* error) override {
    // Edges that came before this wait are stale: the frame waits for the next one.
    const timespec zero{0, 0};
    gpiod_line_event stale;
    while (gpiod_line_event_wait(held_->line, &zero) == 1)
      if (gpiod_line_event_read(held_->line, &stale) != 0) break;
    const auto ns = std::chrono::nanoseconds(timeout).count();
    const timespec ts{time_t(ns / 1000000000), long(ns % 1000000000)};
    const int r = gpiod_line_event_wait(held_->line, &ts);
    if (r == 0) return WaitResult::kTimeout;
    gpiod_line_event event;
    if (r < 0 || gpiod_line_event_read(held_->line, &event) != 0) {
      *error = label_ + ": waiting for an edge: " + std::strerror(errno);
      return WaitResult::kError;
    }
    return WaitResult::kEdge;
  }
  const std::string& name() const override { return label_; }

 private:
  std::unique_ptr<Held> held_;
  std::string label_;
};

// Finds and requests the line (`request` is gpiod's call for the direction); the held line and
// its label ("frame_done (gpiochip0 line 3)"), or nullptr and the error.
template <typename Request>
std::unique_ptr<Held> request_line(const GpioLineRef& line, const std::string& role,
                                   const char* direction, Request request, std::string* label,
                                   std::string* error) {
  auto held = std::make_unique<Held>();
  if (!find_line(line, role + " (" + line.describe() + ")", held.get(), error)) return nullptr;
  if (request(held->line) != 0) {
    *error = request_failure(role, *held, direction);
    return nullptr;
  }
  held->requested = true;
  *label = role + " (" + where(*held) + ")";
  return held;
}

}  // namespace

std::unique_ptr<GpioOutput> open_gpiod_output(const GpioLineRef& line, const std::string& role,
                                              const std::string& consumer, std::string* error) {
  std::string label;
  auto held = request_line(
      line, role, "an output",
      [&](gpiod_line* l) { return gpiod_line_request_output(l, consumer.c_str(), 0); }, &label,
      error);
  if (!held) return nullptr;
  return std::make_unique<GpiodOutput>(std::move(held), std::move(label));
}

std::unique_ptr<GpioInput> open_gpiod_rising_edge_input(const GpioLineRef& line,
                                                        const std::string& role,
                                                        const std::string& consumer,
                                                        std::string* error) {
  std::string label;
  auto held = request_line(
      line, role, "a rising-edge input",
      [&](gpiod_line* l) { return gpiod_line_request_rising_edge_events(l, consumer.c_str()); },
      &label, error);
  if (!held) return nullptr;
  return std::make_unique<GpiodEdgeInput>(std::move(held), std::move(label));
}

}  // namespace spectrast::platform
