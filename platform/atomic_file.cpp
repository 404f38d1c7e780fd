#include "platform/atomic_file.h"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace spectrast::platform {

std::string write_atomically(const std::string& path,
                             const std::function<std::string(const std::string&)>& write) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  const std::string error = write(temp);
  if (!error.empty()) {
    std::remove(temp.c_str());
    return path + ": " + error;
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    return path + ": cannot rename into place: " + reason;
  }
  return {};
}

}  // namespace spectrast::platform
