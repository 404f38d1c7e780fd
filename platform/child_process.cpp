#include "platform/child_process.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace spectrast::platform {

std::string run_program(const std::vector<std::string>& argv, int timeout_s) {
  if (argv.empty()) return "no program to run";
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (const int e = posix_spawn(&pid, argv[0].c_str(), nullptr, nullptr, args.data(), environ))
    return argv[0] + ": cannot start: " + std::strerror(e);
  const timespec step{0, 20 * 1000 * 1000};  // 20 ms between polls
  for (long waited_ms = 0;; waited_ms += 20) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
      if (WIFEXITED(status))
        return argv[0] + " exited with status " + std::to_string(WEXITSTATUS(status));
      return argv[0] + " was stopped by signal " + std::to_string(WTERMSIG(status));
    }
    if (r < 0 && errno != EINTR) return argv[0] + ": waitpid: " + std::strerror(errno);
    if (waited_ms >= long(timeout_s) * 1000) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return argv[0] + " did not finish in " + std::to_string(timeout_s) + " s and was stopped";
    }
    nanosleep(&step, nullptr);
  }
}

}  // namespace spectrast::platform
