// Stage: io. See subprocess.h.
#include "renderer/io/subprocess.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/prctl.h>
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

// Where one stream's bytes go: memory, or the log file, up to the cap; the rest is counted
// (and, with keepHeadAndTail, its last bytes held until the end).
struct Sink {
  std::string* memory = nullptr;
  int file = -1;
  std::uint64_t* total = nullptr;
  std::size_t kept = 0;
  std::string tail;
};

void put(Sink& sink, const char* data, std::size_t n) {
  if (sink.memory) {
    sink.memory->append(data, n);
    return;
  }
  for (std::size_t done = 0; done < n;) {
    const ssize_t w = ::write(sink.file, data + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) break;  // a full disk: the child goes on, its log stops
    done += std::size_t(w);
  }
}

std::size_t tailCap(const SpawnOptions& o) { return o.keepHeadAndTail ? o.outputCap / 4 : 0; }

void take(Sink& sink, const char* data, std::size_t n, const SpawnOptions& o, bool& truncated) {
  *sink.total += n;
  const std::size_t headCap = o.outputCap - tailCap(o);
  const std::size_t room = headCap > sink.kept ? headCap - sink.kept : 0;
  const std::size_t keep = std::min(room, n);
  if (keep > 0) put(sink, data, keep);
  sink.kept += keep;
  if (keep == n || tailCap(o) == 0) {
    if (keep < n) truncated = true;
    return;
  }
  sink.tail.append(data + keep, n - keep);
  if (sink.tail.size() > 2 * tailCap(o)) sink.tail.erase(0, sink.tail.size() - tailCap(o));
}

// The tail held back, after a line that says how much of the middle was cut.
void finish(Sink& sink, const SpawnOptions& o, bool& truncated) {
  if (sink.tail.size() > tailCap(o)) sink.tail.erase(0, sink.tail.size() - tailCap(o));
  if (sink.tail.empty()) return;
  const std::uint64_t cut = *sink.total - sink.kept - sink.tail.size();
  if (cut > 0) {
    truncated = true;
    const std::string line = "\n[zbuf: " + std::to_string(cut) + " bytes cut here; " + std::to_string(*sink.total) +
                             " written in all]\n";
    put(sink, line.data(), line.size());
  }
  put(sink, sink.tail.data(), sink.tail.size());
  sink.kept += sink.tail.size();
  sink.tail.clear();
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
  Sink outSink{twoPipes ? &r.output : nullptr, logFd, &r.outputBytes, 0, {}};
  Sink errSink{&r.errors, -1, &r.errorBytes, 0, {}};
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
      take(sink, buf, std::size_t(got), o, r.truncated);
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
  finish(logSink, o, r.truncated);
  if (twoPipes) finish(errSink, o, r.truncated);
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
  if (!o.workingDirectory.empty()) ::posix_spawn_file_actions_addchdir_np(&actions, o.workingDirectory.c_str());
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

bool becomeSubreaper() { return ::prctl(PR_SET_CHILD_SUBREAPER, 1) == 0; }

namespace {

// Every process descended from `root`, by the parent links of /proc/PID/stat.
std::vector<pid_t> descendantsOf(pid_t root) {
  std::vector<std::pair<pid_t, pid_t>> links;  // (pid, its parent)
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::FILE* f = std::fopen((entry.path() / "stat").c_str(), "r");
    if (!f) continue;  // gone since
    char line[1024];
    const bool read = std::fgets(line, sizeof line, f) != nullptr;
    std::fclose(f);
    if (!read) continue;
    // "PID (COMM) STATE PPID ...": COMM may hold spaces and parentheses, so from the last ')'.
    const char* close = std::strrchr(line, ')');
    char state = 0;
    int parent = 0;
    if (close && std::sscanf(close + 1, " %c %d", &state, &parent) == 2 && state != 'Z')
      links.emplace_back(pid_t(std::stoi(name)), pid_t(parent));
  }
  std::vector<pid_t> found{root};
  for (std::size_t i = 0; i < found.size(); ++i)
    for (const auto& [pid, parent] : links)
      if (parent == found[i]) found.push_back(pid);
  found.erase(found.begin());
  return found;
}

}  // namespace

std::size_t killDescendants() {
  std::size_t killed = 0;
  // Stopped first, then killed, so that none forks while the others are killed; again until
  // none is left (a kill reparents its children to this process, found on the next round).
  for (int round = 0; round < 100; ++round) {
    const std::vector<pid_t> alive = descendantsOf(::getpid());
    if (alive.empty()) break;
    for (pid_t pid : alive) ::kill(pid, SIGSTOP);
    for (pid_t pid : alive) killed += ::kill(pid, SIGKILL) == 0;
    for (int status = 0; ::waitpid(-1, &status, WNOHANG) > 0;) {
    }
    ::usleep(1000);
  }
  for (int status = 0; ::waitpid(-1, &status, WNOHANG) > 0;) {
  }
  return killed;
}

std::string currentExecutable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace zbuf
