// Stage: render. A small persistent pool of worker threads for the pass kernel: parallelFor
// hands out the indices 0 .. n-1 (the caller's thread works too) and returns when all are
// done. What runs in parallel is chosen so that the result never depends on which thread
// took which index (render/pass_kernel.cpp), so the picture is the same with any count.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace zbuf {

class WorkerPool {
 public:
  // threads: the total, the caller included; 0 means one per hardware thread.
  explicit WorkerPool(int threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return int(workers_.size()) + 1; }
  void parallelFor(std::size_t n, const std::function<void(std::size_t)>& body);

 private:
  void work();
  void runShare();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* body_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_{0};
  std::size_t generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
};

}  // namespace zbuf
