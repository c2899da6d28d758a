// The render threads' pool (renderer/render/worker_pool.h): every index of every call runs
// exactly once, whether the workers are spinning, asleep, or late.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <random>
#include <thread>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

#include "renderer/render/worker_pool.h"

using namespace zbuf;

TEST_CASE("a worker pool runs every index once, call after call, spinning, woken from sleep, or after a rest", "[render][threads]") {
  const unsigned seed = 20261217;
  CAPTURE(seed);
  std::mt19937 random(seed);
  for (int threads : {2, 3, 8}) {
    CAPTURE(threads);
    WorkerPool pool(threads);
    REQUIRE(pool.threads() == threads);
    for (int call = 0; call < 400; ++call) {
      CAPTURE(call);
      const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 40)(random);
      std::vector<std::atomic<int>> runs(n);
      pool.parallelFor(n, [&](std::size_t i) {
        if (i % 7 == 3) std::this_thread::sleep_for(std::chrono::microseconds(50));  // a slow index
        runs[i].fetch_add(1);
      });
      int wrong = 0;
      for (const std::atomic<int>& r : runs) wrong += r.load() != 1;
      REQUIRE(wrong == 0);
      // Now and then a pause longer than the spin, so the workers and the caller sleep, or
      // the workers sent to sleep at once.
      if (call % 50 == 49) std::this_thread::sleep_for(WorkerPool::kSpin * 3);
      if (call % 50 == 24) pool.rest();
    }
  }
}

TEST_CASE("a worker late from one call never takes an index of the next", "[render][threads]") {
  // Many short calls back to back, no sleeps: a worker preempted after its last index of one
  // call is still in that call's loop when the caller starts the next. Before the fix (the
  // new call's count was stored while the word a late worker compares against still held the
  // last call's value) such a worker took one index too many: it ran twice, or was counted for
  // the wrong call, and the caller returned early (a crash) or waited for ever (a hang, which
  // the suite's time limit turns into a failure). This is a chance, not a proof: on the 2-core
  // VM, 20 runs of it before the fix all failed (10 wrong, 10 hung); 20 after all passed, in
  // 0.25 s each.
  const unsigned seed = 20261220;
  CAPTURE(seed);
  std::mt19937 random(seed);
  for (int threads : {3, 8}) {
    CAPTURE(threads);
    WorkerPool pool(threads);
    for (int call = 0; call < 60000; ++call) {
      const std::size_t n = std::uniform_int_distribution<std::size_t>(2, 12)(random);
      std::vector<std::atomic<int>> runs(n);
      pool.parallelFor(n, [&](std::size_t i) { runs[i].fetch_add(1); });
      int wrong = 0;
      for (const std::atomic<int>& r : runs) wrong += r.load() != 1;
      if (wrong != 0) {
        CAPTURE(call);
        REQUIRE(wrong == 0);
      }
    }
  }
}

TEST_CASE("a worker pool's calls from one thread after another see each other's writes", "[render][threads]") {
  WorkerPool pool(2);
  std::vector<int> data(1000, 0);
  for (int round = 1; round <= 50; ++round) {
    pool.parallelFor(data.size(), [&](std::size_t i) { data[i] += 1; });
    int wrong = 0;
    for (int v : data) wrong += v != round;
    REQUIRE(wrong == 0);
  }
}

TEST_CASE("a worker pool's shares run once each, and its affine calls every index once, on threads of its own", "[render][threads]") {
  const unsigned seed = 20261218;
  CAPTURE(seed);
  std::mt19937 random(seed);
  for (int threads : {1, 2, 3, 8}) {
    CAPTURE(threads);
    WorkerPool pool(threads);
    for (int call = 0; call < 200; ++call) {
      CAPTURE(call);
      std::vector<std::atomic<int>> shares(static_cast<std::size_t>(threads));
      std::atomic<int> foreignSlots{0};
      pool.forEachShare([&](int share) {
        shares[std::size_t(share)].fetch_add(1);
        foreignSlots += WorkerPool::slot() < 0 || WorkerPool::slot() >= threads;
      });
      int wrong = 0;
      for (const std::atomic<int>& s : shares) wrong += s.load() != 1;
      REQUIRE(wrong == 0);
      REQUIRE(foreignSlots == 0);
      // Uneven indices (some slow), so that threads finish their own range early and help.
      const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 60)(random);
      std::vector<std::atomic<int>> runs(n);
      pool.forEachAffine(n, [&](std::size_t i) {
        if (i % 5 == 1) std::this_thread::sleep_for(std::chrono::microseconds(30));
        runs[i].fetch_add(1);
      });
      for (const std::atomic<int>& r : runs) wrong += r.load() != 1;
      REQUIRE(wrong == 0);
      if (call % 40 == 39) std::this_thread::sleep_for(WorkerPool::kSpin * 3);  // the workers asleep
    }
  }
  CHECK(WorkerPool::slot() == 0);  // a thread outside any pool
}

#ifdef __linux__
namespace {

// The calling thread allowed only `core`; RestoreAffinity puts back the set it had.
void pinCallerTo(int core) {
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(core, &one);
  REQUIRE(sched_setaffinity(0, sizeof one, &one) == 0);
}
struct RestoreAffinity {
  cpu_set_t set;
  ~RestoreAffinity() { sched_setaffinity(0, sizeof set, &set); }
};

// One call of 32 indices, each busy (not asleep: a wake-up there would be the kernel's
// choice, not the pool's) for 20 microseconds: the core on which a worker ran its first
// index, or -1 if no worker joined.
int firstWorkerCoreOfACall(WorkerPool& pool) {
  std::atomic<int> firstCore{-1};
  pool.parallelFor(32, [&](std::size_t) {
    if (WorkerPool::slot() != 0) {
      int none = -1;
      firstCore.compare_exchange_strong(none, sched_getcpu());
    }
    for (const auto end = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
         std::chrono::steady_clock::now() < end;) {}
  });
  return firstCore.load();
}

}  // namespace

TEST_CASE("a worker woken from sleep never starts a call's work on the caller's core", "[render][threads]") {
  // Where the kernel wakes a thread on its waker's core (as on this project's VMs), the worker
  // took that core from the caller; it must move off it before it works. The caller keeps to
  // one core, so that "the caller's core" is one core for the whole test, and lets the worker
  // fall asleep before every call.
  cpu_set_t process;
  REQUIRE(sched_getaffinity(0, sizeof process, &process) == 0);
  if (CPU_COUNT(&process) < 2) {
    WARN("skipped: the process may use one core only");
    return;
  }
  WorkerPool pool(2);  // before the caller is pinned: its worker may use every core
  int callerCore = 0;
  while (!CPU_ISSET(callerCore, &process)) ++callerCore;
  pinCallerTo(callerCore);
  const RestoreAffinity restore{process};
  int callsJoined = 0, startedOnCallersCore = 0;
  // Before the fix, with 3 ms pauses, the worker started 15 of 25 calls it joined there.
  for (int call = 0; call < 40; ++call) {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    const int firstCore = firstWorkerCoreOfACall(pool);
    callsJoined += firstCore >= 0;
    startedOnCallersCore += firstCore == callerCore;
  }
  INFO("calls the worker joined: " << callsJoined << " of 40");
  CHECK(callsJoined > 0);
  CHECK(startedOnCallersCore == 0);
}
#endif

#ifdef __linux__
TEST_CASE("a caller that moves to another core takes its workers off that core too, and never leaves them only its own", "[render][threads]") {
  // The viewer's render thread is woken by the GUI thread, so it runs on one core for one
  // redraw and another for the next. When the worker kept itself off the caller's old core,
  // on two cores it was then allowed only the core the caller had come to, and did not run
  // until the caller stopped: whole redraws drawn by one thread.
  cpu_set_t process;
  REQUIRE(sched_getaffinity(0, sizeof process, &process) == 0);
  if (CPU_COUNT(&process) < 2) {
    WARN("skipped: the process may use one core only");
    return;
  }
  int cores[2] = {0, 0};
  for (int found = 0, core = 0; found < 2; ++core)
    if (CPU_ISSET(core, &process)) cores[found++] = core;
  WorkerPool pool(2);
  const RestoreAffinity restore{process};
  int joined = 0, onCallersCore = 0;
  for (int call = 0; call < 20; ++call) {
    const int callerCore = cores[call % 2];  // the caller changes cores at every call
    pinCallerTo(callerCore);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the worker asleep
    const int workerCore = firstWorkerCoreOfACall(pool);
    joined += workerCore >= 0;
    onCallersCore += workerCore == callerCore;
  }
  INFO("calls the worker joined: " << joined << " of 20");
  CHECK(joined >= 10);  // it has 640 microseconds of indices to arrive in
  CHECK(onCallersCore == 0);
}
#endif

TEST_CASE("waking a pool, asleep or spinning, leaves every call after it whole", "[render][threads]") {
  // wake() runs an index on every thread and holds it until all have come: no index may be
  // lost or run twice around it, and it must return when the pool has one thread or is awake.
  for (int threads : {1, 2, 3, 8}) {
    CAPTURE(threads);
    WorkerPool pool(threads);
    for (int round = 0; round < 20; ++round) {
      CAPTURE(round);
      if (round % 3 == 0) pool.rest();
      pool.wake();
      if (round % 4 == 1) pool.wake();  // already awake
      std::vector<std::atomic<int>> runs(20);
      pool.parallelFor(runs.size(), [&](std::size_t i) { runs[i].fetch_add(1); });
      int wrong = 0;
      for (const std::atomic<int>& r : runs) wrong += r.load() != 1;
      REQUIRE(wrong == 0);
    }
  }
}
