// Writing a file so that readers never see half of it: write a temporary beside the target, then
// rename it into place. On failure the target is left as it was and the temporary is removed.
#pragma once

#include <functional>
#include <string>

namespace spectrast::platform {

// `write` receives the temporary path and returns an empty string on success or an error message.
// Returns the empty string when the file is in place, else a message naming `path`.
std::string write_atomically(const std::string& path,
                             const std::function<std::string(const std::string& temp_path)>& write);

}  // namespace spectrast::platform
