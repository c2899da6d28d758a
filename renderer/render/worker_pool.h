// Stage: render. A small persistent pool of worker threads for the pass kernel: parallelFor
// hands out the indices 0 .. n-1 (the caller's thread works too) and returns when all are
// done. What runs in parallel is chosen so that the result never depends on which thread
// took which index (render/pass_kernel.cpp), so the picture is the same with any count.
//
// Why the waiting spins before it sleeps: a small redraw's parallel phases are shorter than a
// wake-up through a condition variable, so a worker woken that way can arrive after the
// caller has done its share alone, and two threads then draw slower than one. A worker spins
// for kSpin after its last index, the caller for as long while the others finish, then each
// blocks.
//
// Why a worker moves off the caller's core: a kernel may wake a thread on the core of the
// thread that woke it (virtual machines whose vCPUs are packed do), so a worker woken by the
// caller runs on the caller's core, takes it over and spins there while the caller waits to
// run again. A worker that finds itself on the caller's core leaves it (its affinity then
// excludes that core, and no more), and does not spin there. On two cores that leaves it one
// core, and a caller that comes to it (the viewer's render thread, woken by the GUI thread,
// changes cores from redraw to redraw) would have the worker wait there until it stopped:
// such a caller moves the worker's exclusion to its own core before it wakes it.
// docs/performance-history.md has the measurements behind both.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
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
  // body(share) for every share 0 .. threads() - 1, once each, share k on thread k when it is
  // awake to take it (the caller is thread 0), else on whichever thread is. Why: a thread that
  // draws the same stripes, batches and framebuffer every redraw finds them in its own cache,
  // where indices handed out as threads come free move them between cores.
  void forEachShare(const std::function<void(int)>& body);
  // body(i) for i in 0 .. n - 1, once each: thread k first takes, in order, the k-th of
  // threads() contiguous ranges of the indices, then helps with the others' (so a thread
  // keeps the same part of the work from call to call, and none waits while work is left).
  void forEachAffine(std::size_t n, const std::function<void(std::size_t)>& body);
  // The calling thread's place in its pool: 1 .. threads() - 1 on a worker, else 0.
  static int slot();
  // The calling thread's place in this pool: slot() on one of its workers, else 0 (the
  // caller, even a worker of another pool), so that the threads inside one call have
  // distinct places, 0 .. threads() - 1, for arrays of their own.
  int place() const;
  // The workers stop spinning and sleep at once, until the next call: for a caller that
  // hands the cores to other work now (a benchmark timing another renderer next, which a
  // spinning worker would slow).
  void rest();
  // Every worker runs before this returns (or kWakeWait has passed): they then spin for kSpin,
  // so that a call made now finds them on their cores.
  void wake();
  static constexpr std::chrono::microseconds kWakeWait{2000};
  // True while every worker is blocked and none woken (none spinning, none about to run): a
  // call now pays for waking them.
  bool asleep() const { return sleepingWorkers_.load() == int(workers_.size()); }

  static constexpr std::chrono::microseconds kSpin{200};

 private:
  void work();
  void runShare(std::uint32_t generation);
  // True if this thread runs on the core the caller last ran parallelFor on.
  bool onCallersCore() const;
  // Called by the caller on core `cpu`: a worker allowed only that core is allowed the other.
  void rescueWorkersFrom(int cpu);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::atomic<const std::function<void(std::size_t)>*> body_{nullptr};
  std::atomic<std::size_t> count_{0}, completed_{0};
  // The next index to hand out, with its call's generation in the high 32 bits: a worker late
  // for one call can then never take an index of the next (it took one and ran it with the
  // next call's count, and the count of done indices overshot: a deadlock). A call closes the
  // last one's word before it stores its count: a late worker that read the new count with the
  // last call's word took one index too many, ran it twice or with the last call's body.
  std::atomic<std::uint64_t> next_{0};
  std::atomic<std::uint32_t> generation_{0};
  // Workers blocked and not yet woken: a wake counts its sleepers out at once (worker_pool.cpp).
  std::atomic<int> sleepingWorkers_{0};
  std::uint64_t wakes_ = 0;  // under mutex_: how many wakes have counted sleepers out
  std::atomic<bool> callerSleeping_{false}, stop_{false}, resting_{false};
  std::atomic<int> callerCpu_{-1};  // the caller's core at its last parallelFor, -1 unknown
  std::vector<int> cores_;  // the cores the process was allowed when the pool was made
  std::vector<std::atomic<int>> offCore_;  // per worker: the core its affinity excludes, -1 none
};

}  // namespace zbuf
