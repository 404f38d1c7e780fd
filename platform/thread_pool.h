// A fixed pool of worker threads that runs an indexed job over [0, count), handing indices out in
// order from an atomic counter. Which thread runs which index varies; callers make every index
// independent (as tiles are), so the result does not.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace spectrast::platform {

class ThreadPool {
 public:
  // threads == 0 means one per hardware thread. A pool of 1 runs jobs on the calling thread.
  explicit ThreadPool(unsigned threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned size() const { return size_; }

  // Calls job(worker, index) for every index; worker is in [0, size()). Returns when all are done.
  void run(uint32_t count, const std::function<void(unsigned worker, uint32_t index)>& job);

 private:
  void work(unsigned worker);
  void drain(unsigned worker);

  unsigned size_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(unsigned, uint32_t)>* job_ = nullptr;
  uint32_t count_ = 0;
  uint32_t next_ = 0;
  unsigned busy_ = 0;
  uint64_t generation_ = 0;
  bool stopping_ = false;
};

}  // namespace spectrast::platform
