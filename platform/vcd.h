// Simulated GPIO: every line change is recorded with its time (nanoseconds since the recorder
// started, from the steady clock) and written as a Value Change Dump (IEEE 1364 section 18),
// which GTKWave and sigrok-cli read. A simulated tearing-effect input pulses at a fixed rate.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "platform/gpio.h"

namespace spectrast::platform {

class VcdRecorder {
 public:
  // keep_changes: store every change for write(); without it changes are only counted, so a
  // program that runs for days without writing a dump keeps its memory flat.
  explicit VcdRecorder(bool keep_changes = true);
  // Declares a 1-bit wire, initially low; returns its index.
  int add_wire(const std::string& name);
  void change(int wire, bool high);
  uint64_t now_ns() const;
  // Writes the dump atomically; "" or an error naming the file.
  std::string write(const std::string& path) const;
  size_t change_count() const { return count_; }

 private:
  struct Change {
    uint64_t t_ns;
    int wire;
    bool high;
  };
  std::chrono::steady_clock::time_point start_;
  std::vector<std::string> wires_;
  std::vector<Change> changes_;
  bool keep_changes_;
  size_t count_ = 0;
};

std::unique_ptr<GpioOutput> make_sim_output(VcdRecorder& vcd, const std::string& name);
// Pulses (1 microsecond high) every `period`, from the recorder's start; recorded as a wire.
// A period of 0 never pulses: a panel whose tearing-effect line is not connected.
std::unique_ptr<GpioInput> make_sim_tearing_effect(VcdRecorder& vcd, const std::string& name,
                                                   std::chrono::microseconds period);

}  // namespace spectrast::platform
