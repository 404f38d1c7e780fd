// The programs' command lines and exit codes, the same for every program (README, "Exit codes"):
//   0  done (also --help and --version)
//   1  bad input or a failure while running: a scene, mesh, profile or pack that cannot be used,
//      a device that cannot be opened, a file that cannot be written
//   2  a usage error: an unknown option, a missing or malformed argument
#pragma once

#include <optional>

#include <CLI/CLI.hpp>

namespace spectrast::apps {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// Parses argv into `app`; an exit code when the program should stop here: after --help or
// --version (0), or a usage error, printed with CLI11's message (2).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message
    return kExitUsage;
  }
  return std::nullopt;
}

}  // namespace spectrast::apps
