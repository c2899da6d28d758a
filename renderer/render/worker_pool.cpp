// Stage: render. See worker_pool.h.
#include "renderer/render/worker_pool.h"

#ifdef __linux__
#include <pthread.h>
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
#ifdef __linux__
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0)
    for (int core = 0; core < CPU_SETSIZE; ++core)
      if (CPU_ISSET(core, &allowed)) cores_.push_back(core);
#endif
  offCore_ = std::vector<std::atomic<int>>(std::size_t(std::max(0, threads - 1)));
  for (std::atomic<int>& off : offCore_) off.store(-1);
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

void WorkerPool::wake() {
  if (workers_.empty()) return;
  const int n = threads();
  std::atomic<int> arrived{0};
  const auto deadline = std::chrono::steady_clock::now() + kWakeWait;
  // One index per thread, each held until all have arrived: a thread holding one cannot take
  // another, so every worker takes one (unless the deadline passes: a loaded machine).
  parallelFor(std::size_t(n), [&](std::size_t) {
    arrived.fetch_add(1);
    while (arrived.load() < n && std::chrono::steady_clock::now() < deadline) relax();
  });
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

#ifdef __linux__
namespace {
cpu_set_t allBut(const std::vector<int>& cores, int cpu) {
  cpu_set_t others;
  CPU_ZERO(&others);
  for (int core : cores)
    if (core != cpu) CPU_SET(core, &others);
  return others;
}
}  // namespace
#endif

void WorkerPool::rescueWorkersFrom(int cpu) {
#ifdef __linux__
  // Kept off one of two cores, a worker may run only on the other: if that is where the
  // caller is now, it would wait there until the caller stopped. With more cores it always
  // has another, and moves itself when it needs to (work()), which costs the caller nothing.
  if (cpu < 0 || cores_.size() != 2) return;
  const cpu_set_t others = allBut(cores_, cpu);  // never empty: one of two cores is left out
  for (std::size_t w = 0; w < workers_.size(); ++w) {
    const int off = offCore_[w].load(std::memory_order_relaxed);
    if (off < 0 || off == cpu) continue;
    pthread_setaffinity_np(workers_[w].native_handle(), sizeof others, &others);
    offCore_[w].store(cpu, std::memory_order_relaxed);
  }
#else
  (void)cpu;
#endif
}

void WorkerPool::work() {
  std::uint32_t seen = 0;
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
    if (onCallersCore()) {
      const int callerCpu = callerCpu_.load(std::memory_order_relaxed);
      const cpu_set_t others = allBut(cores_, callerCpu);
      if (CPU_COUNT(&others) > 0 && sched_setaffinity(0, sizeof others, &others) == 0)
        offCore_[std::size_t(tSlot - 1)].store(callerCpu, std::memory_order_relaxed);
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
  const int cpu = currentCpu();
  rescueWorkersFrom(cpu);  // before the wake
  callerCpu_.store(cpu, std::memory_order_relaxed);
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
