#include "platform/vcd.h"

#include <cstdio>
#include <ctime>
#include <thread>

#include "platform/atomic_file.h"

namespace spectrast::platform {
namespace {

// VCD identifiers: printable ASCII from '!'.
std::string identifier(int wire) {
  std::string id;
  do {
    id += char('!' + wire % 94);
    wire /= 94;
  } while (wire > 0);
  return id;
}

class SimOutput : public GpioOutput {
 public:
  SimOutput(VcdRecorder& vcd, std::string name)
      : vcd_(vcd), name_(std::move(name)), wire_(vcd.add_wire(name_)) {}
  std::string set(bool high) override {
    vcd_.change(wire_, high);
    return {};
  }
  const std::string& name() const override { return name_; }

 private:
  VcdRecorder& vcd_;
  std::string name_;
  int wire_;
};

class SimTearingEffect : public GpioInput {
 public:
  SimTearingEffect(VcdRecorder& vcd, std::string name, std::chrono::microseconds period)
      : vcd_(vcd),
        name_(std::move(name)),
        wire_(vcd.add_wire(name_)),
        period_ns_(uint64_t(period.count()) * 1000) {}
  WaitResult wait_rising(std::chrono::milliseconds timeout, std::string*) override {
    if (period_ns_ == 0) {  // never pulses
      std::this_thread::sleep_for(timeout);
      return WaitResult::kTimeout;
    }
    const uint64_t now = vcd_.now_ns();
    const uint64_t next = (now / period_ns_ + 1) * period_ns_;
    if (next - now > uint64_t(timeout.count()) * 1000000) {
      std::this_thread::sleep_for(timeout);
      return WaitResult::kTimeout;
    }
    std::this_thread::sleep_for(std::chrono::nanoseconds(next - now));
    vcd_.change(wire_, true);
    vcd_.change(wire_, false);  // the edge is what the loop waits for; the pulse is short
    return WaitResult::kEdge;
  }
  const std::string& name() const override { return name_; }

 private:
  VcdRecorder& vcd_;
  std::string name_;
  int wire_;
  uint64_t period_ns_;
};

}  // namespace

VcdRecorder::VcdRecorder(bool keep_changes)
    : start_(std::chrono::steady_clock::now()), keep_changes_(keep_changes) {}

int VcdRecorder::add_wire(const std::string& name) {
  wires_.push_back(name);
  return int(wires_.size()) - 1;
}

uint64_t VcdRecorder::now_ns() const {
  return uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::steady_clock::now() - start_)
                      .count());
}

void VcdRecorder::change(int wire, bool high) {
  ++count_;
  if (keep_changes_) changes_.push_back({now_ns(), wire, high});
}

std::string VcdRecorder::write(const std::string& path) const {
  return write_atomically(path, [&](const std::string& temp) -> std::string {
    FILE* f = std::fopen(temp.c_str(), "w");
    if (f == nullptr) return "cannot open for writing";
    const std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
    std::fprintf(f, "$date %s UTC $end\n$version spectrast-sim $end\n$timescale 1ns $end\n", date);
    std::fprintf(f, "$scope module board $end\n");
    for (size_t w = 0; w < wires_.size(); ++w) {
      std::fprintf(f, "$var wire 1 %s %s $end\n", identifier(int(w)).c_str(), wires_[w].c_str());
    }
    std::fprintf(f, "$upscope $end\n$enddefinitions $end\n#0\n$dumpvars\n");
    for (size_t w = 0; w < wires_.size(); ++w) std::fprintf(f, "0%s\n", identifier(int(w)).c_str());
    std::fprintf(f, "$end\n");
    uint64_t last = 0;
    for (const Change& c : changes_) {
      // A change in the same nanosecond as the previous one gets the next nanosecond: every
      // pulse stays visible to readers that collapse equal timestamps.
      const uint64_t t = c.t_ns <= last ? last + 1 : c.t_ns;
      std::fprintf(f, "#%llu\n%d%s\n", static_cast<unsigned long long>(t), c.high ? 1 : 0,
                   identifier(c.wire).c_str());
      last = t;
    }
    return std::fclose(f) == 0 ? "" : "cannot close";
  });
}

std::unique_ptr<GpioOutput> make_sim_output(VcdRecorder& vcd, const std::string& name) {
  return std::make_unique<SimOutput>(vcd, name);
}

std::unique_ptr<GpioInput> make_sim_tearing_effect(VcdRecorder& vcd, const std::string& name,
                                                   std::chrono::microseconds period) {
  return std::make_unique<SimTearingEffect>(vcd, name, period);
}

}  // namespace spectrast::platform
