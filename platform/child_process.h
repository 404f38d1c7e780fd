// Running another program by its argument vector, with no shell between (so a path with a space
// or a `;` is one argument, never a command), bounded in time.
#pragma once

#include <string>
#include <vector>

namespace spectrast::platform {

// Runs argv[0] (a path) with argv, waits at most `timeout_s` seconds (then kills it); "" when it
// exited 0, else what happened: could not start, killed after the time limit, its exit status
// or signal.
std::string run_program(const std::vector<std::string>& argv, int timeout_s);

}  // namespace spectrast::platform
