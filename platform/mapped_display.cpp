#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "platform/display.h"

namespace spectrast::platform {
namespace {

class MappedDisplay : public Display {
 public:
  MappedDisplay(const DisplayGeometry& g, int fd, uint8_t* map, size_t bytes)
      : fd_(fd), map_(map), bytes_(bytes) {
    geometry_ = g;
  }
  ~MappedDisplay() override {
    munmap(map_, bytes_);
    close(fd_);
  }
  uint8_t* pixels() override { return map_; }
  std::string present() override {
    // A mapped file is shared with any reader already; flush so a snapshot sees whole frames.
    if (msync(map_, bytes_, MS_SYNC) != 0) return std::string("msync: ") + std::strerror(errno);
    return {};
  }

 private:
  int fd_;
  uint8_t* map_;
  size_t bytes_;
};

}  // namespace

std::unique_ptr<Display> open_mapped_display(const std::string& path, const DisplayGeometry& g,
                                             bool create, std::string* error) {
  if (g.width <= 0 || g.height <= 0 || g.stride < g.width * g.layout.bytes_per_pixel()) {
    *error = path + ": stride " + std::to_string(g.stride) +
             " is smaller than width times bytes per pixel";
    return nullptr;
  }
  const size_t bytes = size_t(g.stride) * g.height;
  const int fd = open(path.c_str(), O_RDWR | (create ? O_CREAT : 0), 0644);
  if (fd < 0) {
    *error = path + ": cannot open: " + std::strerror(errno);
    return nullptr;
  }
  struct stat st {};
  fstat(fd, &st);
  if (create && S_ISREG(st.st_mode) && size_t(st.st_size) != bytes &&
      ftruncate(fd, off_t(bytes)) != 0) {
    *error = path + ": cannot size to " + std::to_string(bytes) + " bytes: " + std::strerror(errno);
    close(fd);
    return nullptr;
  }
  void* map = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (map == MAP_FAILED) {
    *error = path + ": cannot map " + std::to_string(bytes) + " bytes: " + std::strerror(errno);
    close(fd);
    return nullptr;
  }
  return std::make_unique<MappedDisplay>(g, fd, static_cast<uint8_t*>(map), bytes);
}

}  // namespace spectrast::platform
