// Stage: render. See worker_pool.h.
#include "renderer/render/worker_pool.h"

#ifdef __linux__
#include <sched.h>
#endif

namespace zbuf {

namespace {

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins until done() or kSpin has passed, or giveUp() says to stop; true if done() came first.
template <typename Done, typename GiveUp>
bool spinUntil(const Done& done, const GiveUp& giveUp) {
  const auto deadline = std::chrono::steady_clock::now() + WorkerPool::kSpin;
  for (int i = 0;; ++i) {
    if (done()) return true;
    relax();
    if ((i & 63) == 63 && (giveUp() || std::chrono::steady_clock::now() > deadline)) return done();
  }
}

int currentCpu() {
#ifdef __linux__
  return sched_getcpu();
#else
  return -1;
#endif
}

thread_local int tSlot = 0;
thread_local const WorkerPool* tPool = nullptr;

}  // namespace

WorkerPool::WorkerPool(int threads) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < threads; ++i)
    workers_.emplace_back([this, i] {
      tSlot = i;
      tPool = this;
      work();
    });
}

int WorkerPool::slot() { return tSlot; }

int WorkerPool::place() const { return tPool == this ? tSlot : 0; }

void WorkerPool::rest() {
  if (workers_.empty()) return;
  resting_.store(true);
  // Returns once every worker sleeps, so that none is spinning when the caller goes on.
  while (sleepingWorkers_.load() < int(workers_.size())) relax();
}

void WorkerPool::forEachShare(const std::function<void(int)>& body) {
  const int n = threads();
  if (n == 1) return body(0);
  std::vector<std::atomic<bool>> taken(static_cast<std::size_t>(n));
  parallelFor(std::size_t(n), [&](std::size_t) {
    // Each index takes one share, its own thread's if still free: n indices for n shares.
    int share = place();
    if (taken[std::size_t(share)].exchange(true))
      for (share = 0; taken[std::size_t(share)].exchange(true);) ++share;
    body(share);
  });
}

void WorkerPool::forEachAffine(std::size_t n, const std::function<void(std::size_t)>& body) {
  const std::size_t shares = std::size_t(threads());
  if (shares == 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  const auto end = [&](std::size_t share) { return n * (share + 1) / shares; };
  std::vector<std::atomic<std::size_t>> next(shares);
  for (std::size_t k = 0; k < shares; ++k) next[k] = n * k / shares;
  forEachShare([&](int share) {
    for (std::size_t j = 0; j < shares; ++j) {
      const std::size_t k = (std::size_t(share) + j) % shares;
      for (std::size_t i; (i = next[k].fetch_add(1)) < end(k);) body(i);
    }
  });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::runShare(std::uint32_t generation) {
  std::uint64_t claim = next_.load();
  for (;;) {
    if (std::uint32_t(claim >> 32) != generation) return;
    const std::size_t i = std::size_t(claim & 0xffffffffu), n = count_.load();
    if (i >= n) return;
    if (!next_.compare_exchange_weak(claim, claim + 1)) continue;  // claim now holds the current value
    (*body_.load())(i);
    // The last index done wakes a caller that stopped spinning.
    if (completed_.fetch_add(1) + 1 == n && callerSleeping_.load()) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_all();
    }
    claim = next_.load();
  }
}

bool WorkerPool::onCallersCore() const {
  const int caller = callerCpu_.load(std::memory_order_relaxed);
  return caller >= 0 && currentCpu() == caller;
}

void WorkerPool::work() {
  std::uint32_t seen = 0;
  // Allowed every core the process may use; moved off one only when the caller is on it.
#ifdef __linux__
  cpu_set_t processCores;
  const bool haveCores = sched_getaffinity(0, sizeof processCores, &processCores) == 0;
#endif
  for (;;) {
    const auto fresh = [&] { return stop_.load() || generation_.load() != seen; };
    // No spinning on the caller's core: the caller would wait for it to stop.
    if (!spinUntil(fresh, [&] { return resting_.load(std::memory_order_relaxed) || onCallersCore(); })) {
      std::unique_lock<std::mutex> lock(mutex_);
      ++sleepingWorkers_;
      const std::uint64_t wakesBefore = wakes_;
      wake_.wait(lock, fresh);
      // Counted out by the call that woke it (parallelFor), unless it never blocked.
      if (wakes_ == wakesBefore) --sleepingWorkers_;
    }
    if (stop_.load()) return;
    seen = generation_.load();
#ifdef __linux__
    // Woken onto the caller's core: leave it for any other of the process's (the scheduler
    // moves the thread at once). The affinity then stays until the caller comes to this core.
    if (haveCores && onCallersCore()) {
      cpu_set_t others = processCores;
      CPU_CLR(callerCpu_.load(std::memory_order_relaxed), &others);
      if (CPU_COUNT(&others) > 0) sched_setaffinity(0, sizeof others, &others);
    }
#endif
    runShare(seen);
  }
}

void WorkerPool::parallelFor(std::size_t n, const std::function<void(std::size_t)>& body) {
  if (n == 0) return;
  if (workers_.empty() || n == 1 || n > 0xffffffffu) {  // the index has 32 bits beside the generation
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  // The last generation's indices are all done (this call waited for them), so no worker
  // is inside body: the new one can be published.
  const std::uint32_t generation = generation_.load() + 1;
  // First closed: a worker still in the last call's runShare, between its load of next_ and
  // its compare-exchange, may read the count stored below; its exchange must then fail, and
  // does, since next_ no longer holds the last call's value. The closed index is past any n.
  next_.store(std::uint64_t(generation) << 32 | 0xffffffffu);
  body_.store(&body);
  count_.store(n);
  completed_.store(0);
  next_.store(std::uint64_t(generation) << 32);
  callerCpu_.store(currentCpu(), std::memory_order_relaxed);
  resting_.store(false, std::memory_order_relaxed);
  generation_.store(generation);
  if (sleepingWorkers_.load() > 0) {
    std::lock_guard<std::mutex> lock(mutex_);  // a worker between its check and its wait holds it
    // The woken are awake from now, not from when the kernel first runs them: asleep() must
    // not say "cold" while a worker it woke waits to be scheduled, and rest() waits for it.
    if (sleepingWorkers_.load() > 0) {
      sleepingWorkers_.store(0);
      ++wakes_;
    }
    wake_.notify_all();
  }
  runShare(generation);
  const auto finished = [&] { return completed_.load() == n; };
  if (!spinUntil(finished, [] { return false; })) {
    std::unique_lock<std::mutex> lock(mutex_);
    callerSleeping_ = true;
    done_.wait(lock, finished);
    callerSleeping_ = false;
  }
}

}  // namespace zbuf
