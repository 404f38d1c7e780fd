#include "platform/atomic_file.h"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace spectrast::platform {

std::string write_atomically(const std::string& path,
                             const std::function<std::string(const std::string&)>& write) {
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
    return path + ": the folder " + folder.string() + " does not exist";
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  std::string error = write(temp);
  if (!error.empty()) {
    std::remove(temp.c_str());
    // A writer's message names the file it opened: the user's is `path`.
    for (size_t at = error.find(temp); at != std::string::npos; at = error.find(temp, at))
      error.replace(at, temp.size(), path);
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
