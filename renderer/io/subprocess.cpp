// Stage: io. See subprocess.h.
#include "renderer/io/subprocess.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace zbuf {
namespace {

struct Pipe {
  int read = -1, write = -1;
  bool open() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return false;
    read = fds[0], write = fds[1];
    return true;
  }
  void closeRead() {
    if (read >= 0) ::close(read);
    read = -1;
  }
  void closeWrite() {
    if (write >= 0) ::close(write);
    write = -1;
  }
};

// Where one stream's bytes go: memory, or the log file, up to the cap; the rest is counted.
struct Sink {
  std::string* memory = nullptr;
  int file = -1;
  std::uint64_t* total = nullptr;
  std::size_t kept = 0;
};

void take(Sink& sink, const char* data, std::size_t n, std::size_t cap, bool& truncated) {
  *sink.total += n;
  const std::size_t room = cap > sink.kept ? cap - sink.kept : 0;
  const std::size_t keep = std::min(room, n);
  if (keep < n) truncated = true;
  if (keep == 0) return;
  if (sink.memory) {
    sink.memory->append(data, keep);
  } else {
    for (std::size_t done = 0; done < keep;) {
      const ssize_t w = ::write(sink.file, data + done, keep - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) break;  // a full disk: the child goes on, its log stops
      done += std::size_t(w);
    }
  }
  sink.kept += keep;
}

}  // namespace

std::string SpawnResult::describe() const {
  switch (end) {
    case End::Exited: return "exit status " + std::to_string(exitCode);
    case End::Signalled: {
      const char* name = ::strsignal(signal);
      return "killed by signal " + std::to_string(signal) + (name ? std::string(" (") + name + ")" : std::string());
    }
    case End::TimedOut: return "stopped at the time limit";
    case End::Stopped: return "stopped";
    case End::NotStarted: return "not started: " + startError;
  }
  return "unknown";
}

namespace {

// Reads the child's pipes (closing them), applies the limits and reaps it.
SpawnResult watch(pid_t pid, int outFd, int errFd, int logFd, const SpawnOptions& o,
                  std::chrono::steady_clock::time_point t0, SpawnResult r) {
  Pipe out{outFd, -1}, err{errFd, -1};
  const bool twoPipes = logFd < 0;
  Sink outSink{twoPipes ? &r.output : nullptr, logFd, &r.outputBytes};
  Sink errSink{&r.errors, -1, &r.errorBytes};
  Sink& logSink = outSink;  // with a log, both streams share it and its cap
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  int status = 0;
  bool exited = false;
  double exitedAt = 0;
  auto kill = [&](SpawnResult::End why) {
    if (o.ownGroup) ::kill(-pid, SIGKILL);
    ::kill(pid, SIGKILL);
    r.end = why;
  };
  char buf[1 << 16];
  double lastWatch = 0;
  while (out.read >= 0 || err.read >= 0) {
    pollfd fds[2];
    nfds_t n = 0;
    if (out.read >= 0) fds[n++] = {out.read, POLLIN, 0};
    if (err.read >= 0) fds[n++] = {err.read, POLLIN, 0};
    const int ready = ::poll(fds, n, 50);
    if (ready < 0 && errno != EINTR) break;
    for (nfds_t i = 0; ready > 0 && i < n; ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Pipe& p = fds[i].fd == out.read ? out : err;
      const ssize_t got = ::read(p.read, buf, sizeof buf);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        p.closeRead();
        continue;
      }
      Sink& sink = &p == &out ? logSink : (twoPipes ? errSink : logSink);
      take(sink, buf, std::size_t(got), o.outputCap, r.truncated);
    }
    const double t = elapsed();
    if (!exited && ::waitpid(pid, &status, WNOHANG) == pid) {
      exited = true, exitedAt = t;
      if (o.ownGroup) ::kill(-pid, SIGKILL);  // what it left running
    }
    // A grandchild that escaped the group may hold the pipes open: stop reading soon after.
    if (exited && t - exitedAt > 1.0) break;
    if (r.end != SpawnResult::End::NotStarted) continue;  // killed: reading what is left
    if (!exited && o.timeoutSeconds > 0 && t > o.timeoutSeconds) {
      kill(SpawnResult::End::TimedOut);
    } else if (!exited && o.keepGoing && t - lastWatch >= 0.1) {
      lastWatch = t;
      if (!o.keepGoing(pid)) kill(SpawnResult::End::Stopped);
    }
  }
  out.closeRead(), err.closeRead();
  if (logFd >= 0) ::close(logFd);
  if (!exited) {
    // Its output is closed but it runs on: wait for its end within the limit.
    for (;;) {
      const pid_t w = ::waitpid(pid, &status, WNOHANG);
      if (w == pid || (w < 0 && errno != EINTR)) break;
      const double t = elapsed();
      if (r.end == SpawnResult::End::NotStarted && o.timeoutSeconds > 0 && t > o.timeoutSeconds)
        kill(SpawnResult::End::TimedOut);
      else if (r.end == SpawnResult::End::NotStarted && o.keepGoing && !o.keepGoing(pid))
        kill(SpawnResult::End::Stopped);
      ::usleep(t < 1 ? 2000 : 20000);
    }
    if (o.ownGroup) ::kill(-pid, SIGKILL);
  }
  r.seconds = elapsed();
  if (r.end == SpawnResult::End::NotStarted) {
    if (WIFEXITED(status)) r.end = SpawnResult::End::Exited, r.exitCode = WEXITSTATUS(status);
    else r.end = SpawnResult::End::Signalled, r.signal = WTERMSIG(status);
  }
  return r;
}

}  // namespace

SpawnResult runProcess(const SpawnOptions& o) {
  SpawnResult r;
  if (o.argv.empty()) {
    r.startError = "no program given";
    return r;
  }
  // Everything the child needs exists before it starts.
  std::vector<char*> argv;
  for (const std::string& a : o.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  int logFd = -1;
  if (!o.logFile.empty()) {
    logFd = ::open(o.logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (logFd < 0) {
      r.startError = o.logFile + ": " + std::strerror(errno);
      return r;
    }
  }
  Pipe out, err;
  const bool twoPipes = logFd < 0;
  if (!out.open() || (twoPipes && !err.open())) {
    r.startError = std::string("no pipe: ") + std::strerror(errno);
    out.closeRead(), out.closeWrite(), err.closeRead(), err.closeWrite();
    if (logFd >= 0) ::close(logFd);
    return r;
  }

  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawnattr_init(&attr);
  ::posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  ::posix_spawn_file_actions_adddup2(&actions, out.write, 1);
  ::posix_spawn_file_actions_adddup2(&actions, twoPipes ? err.write : out.write, 2);
  // Every signal at its default and none blocked, whatever this process ignores or blocks;
  // its own process group when asked.
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  ::posix_spawnattr_setsigmask(&attr, &none);
  ::posix_spawnattr_setsigdefault(&attr, &all);
  ::posix_spawnattr_setpgroup(&attr, 0);
  ::posix_spawnattr_setflags(&attr, (o.ownGroup ? POSIX_SPAWN_SETPGROUP : 0) | POSIX_SPAWN_SETSIGMASK |
                                        POSIX_SPAWN_SETSIGDEF);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = -1;
  const bool onPath = o.argv[0].find('/') == std::string::npos;
  const int rc = onPath ? ::posix_spawnp(&pid, argv[0], &actions, &attr, argv.data(), environ)
                        : ::posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  ::posix_spawnattr_destroy(&attr);
  out.closeWrite(), err.closeWrite();
  if (rc != 0) {
    r.startError = o.argv[0] + ": " + std::strerror(rc);
    out.closeRead(), err.closeRead();
    if (logFd >= 0) ::close(logFd);
    return r;
  }

  return watch(pid, out.read, err.read, logFd, o, t0, std::move(r));
}

SpawnResult watchProcess(pid_t pid, int outputFd, const SpawnOptions& options) {
  SpawnOptions o = options;
  o.logFile.clear();
  return watch(pid, outputFd, -1, -1, o, std::chrono::steady_clock::now(), SpawnResult{});
}

std::string currentExecutable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace zbuf
