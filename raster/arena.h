// A bump allocator over memory the caller owns (a static array on a board, one heap block on a
// host). Used to lay out the frame's buffers once, before the first frame; nothing is freed.
#pragma once

#include <cstddef>
#include <cstdint>

namespace spectrast::raster {

class Arena {
 public:
  // base == nullptr measures: take() hands out nothing but still counts the bytes a layout needs.
  Arena(void* base, size_t capacity) : base_(static_cast<uint8_t*>(base)), capacity_(capacity) {}

  template <class T>
  T* take(size_t count) {
    const size_t aligned = (used_ + alignof(T) - 1) & ~(alignof(T) - 1);
    const size_t bytes = count * sizeof(T);
    if (count != 0 && bytes / count != sizeof(T)) {  // size overflow
      failed_ = true;
      return nullptr;
    }
    used_ = aligned + bytes;
    if (base_ == nullptr || used_ > capacity_) {
      failed_ = failed_ || base_ != nullptr;
      return nullptr;
    }
    return reinterpret_cast<T*>(base_ + aligned);
  }

  size_t used() const { return used_; }
  bool failed() const { return failed_; }

 private:
  uint8_t* base_;
  size_t capacity_;
  size_t used_ = 0;
  bool failed_ = false;
};

}  // namespace spectrast::raster
