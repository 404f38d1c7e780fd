#include "platform/install_paths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace spectrast::platform {

namespace fs = std::filesystem;

std::string installed_data_dir(const std::string& program) {
  return (fs::path(program).parent_path().parent_path() / "share" / "spectrast").string();
}

std::string data_dir() {
  if (const char* env = std::getenv("SPECTRAST_DATA_DIR"); env != nullptr && *env != '\0')
    return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const std::string installed = ec ? std::string() : installed_data_dir(self.string());
  if (!installed.empty() && fs::is_directory(fs::path(installed) / "data" / "metals", ec))
    return installed;
  if (fs::is_directory(fs::path(SPECTRAST_SOURCE_DIR) / "data" / "metals", ec))
    return SPECTRAST_SOURCE_DIR;
  return installed.empty() ? std::string(SPECTRAST_SOURCE_DIR) : installed;
}

}  // namespace spectrast::platform
