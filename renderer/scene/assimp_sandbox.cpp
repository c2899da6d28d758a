// Stage: scene. See assimp_sandbox.h.
#include "renderer/scene/assimp_sandbox.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <string_view>

#include <fcntl.h>
#include <unistd.h>

#include "renderer/io/module_loader.h"
#include "renderer/io/subprocess.h"
#include "renderer/scene/assimp_import.h"
#include "renderer/scene/load_scene.h"

namespace zbuf {
namespace {

constexpr const char* kHelperName = "zbuf-import";

void writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    bytes.remove_prefix(std::size_t(n));
  }
}

// The last resort when there is no helper: a forked child imports. Safe only as far as no
// other thread holds a lock the import needs (assimp_sandbox.h).
pid_t forkImporter(const std::string& path, int readFd, int writeFd, std::uint64_t allowance, unsigned cpuSeconds) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  ::close(readFd);
  limitImportProcess(allowance, cpuSeconds);
  writeAll(writeFd, importReport(path));
  ::close(writeFd);
  ::_exit(0);
}

}  // namespace

// 10 s plus 2 s per MiB, at most 300 s. Every file of assimp-testmodels imports in well
// under 10 s; a 382-byte PLY found by fuzz_assimp loops inside Assimp until it is stopped,
// and a flat 300 s made zbuf look hung for five minutes.
unsigned importCpuSeconds(std::uintmax_t fileBytes) {
  const std::uintmax_t mib = (fileBytes + (1u << 20) - 1) >> 20;
  return unsigned(std::min<std::uintmax_t>(300, 10 + 2 * mib));
}

// 512 MiB plus 32 times the file's size (Assimp's own structures for a real mesh take a few
// times its text; a file whose counts lie fills memory instead, and a cap near the machine's
// size let a 150-byte OFF file take 50 s and 7.5 GB), and never more than half the machine's
// memory.
std::uint64_t importMemoryAllowance(std::uintmax_t fileBytes) {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  const std::uint64_t half =
      pages > 0 && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize) / 2 : std::uint64_t(8) << 30;
  const std::uint64_t wanted =
      (std::uint64_t(512) << 20) + std::uint64_t(std::min<std::uintmax_t>(fileBytes, std::uintmax_t(1) << 40)) * 32;
  return std::min(half, wanted);
}

std::string importHelperPath() {
  const std::string dir = moduleDirectory(kHelperName);
  if (dir.empty()) return {};
  const std::string file = (std::filesystem::path(dir) / kHelperName).string();
  return ::access(file.c_str(), X_OK) == 0 ? file : std::string();
}

std::string importInSandbox(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::uintmax_t fileBytes = ec ? 0 : size;
  const std::uint64_t allowance = importMemoryAllowance(fileBytes);
  const unsigned cpuSeconds = importCpuSeconds(fileBytes);
  // The clock is only a backstop, for a child that waits without using the processor (a
  // FIFO named as a scene, a stuck file system): three times the processor time and more.
  const auto wallLimit = std::chrono::seconds(3 * cpuSeconds + 30);

  const std::string helper = importHelperPath();
  SpawnOptions spawn;
  spawn.ownGroup = false;  // a Ctrl+C stops the import with the program
  spawn.timeoutSeconds = std::chrono::duration<double>(wallLimit).count();
  spawn.outputCap = std::size_t(allowance);  // the report is held in the helper's memory too
  // Resident memory the importer may reach before it is stopped: under AddressSanitizer the
  // address-space cap is off and this is the only one. A new helper starts small; a forked
  // child starts with all of this process.
  std::uint64_t residentCap = allowance + (std::uint64_t(256) << 20);
  bool overMemory = false;
  spawn.keepGoing = [&](pid_t pid) {
    overMemory = memoryUse(int(pid)).residentBytes > residentCap;
    return !overMemory;
  };
  SpawnResult run;
  if (!helper.empty()) {
    spawn.argv = {helper, std::to_string(allowance), std::to_string(cpuSeconds), path};
    run = runProcess(spawn);
  }
  if (helper.empty() || run.end == SpawnResult::End::NotStarted) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
      throw SceneError(path + ": cannot start the importer (" + std::strerror(errno) + ")");
    residentCap = allowance + memoryUse(int(::getpid())).residentBytes;
    const pid_t pid = forkImporter(path, fds[0], fds[1], allowance, cpuSeconds);
    ::close(fds[1]);
    if (pid < 0) {
      ::close(fds[0]);
      throw SceneError(path + ": cannot start the importer (" + std::strerror(errno) + ")");
    }
    run = watchProcess(pid, fds[0], spawn);
  }
  const bool overTime = run.end == SpawnResult::End::TimedOut;
  std::string& report = run.output;
  if (run.truncated) throw SceneError(path + ": the importer's result is larger than the memory it may use");
  if (overMemory)
    throw SceneError(path + ": the file needs more memory than the importer may use (is it corrupt?)");
  if (overTime)
    throw SceneError(path + ": the importer did not finish within " +
                     std::to_string(std::chrono::duration_cast<std::chrono::seconds>(wallLimit).count()) +
                     " s (is the file a pipe or on a stuck file system?)");
  if (run.end == SpawnResult::End::Signalled) {
    // SIGXCPU at the soft limit; SIGKILL from the kernel at the hard one a second later.
    if (run.signal == SIGXCPU || run.signal == SIGKILL)
      throw SceneError(path + ": the importer used more than " + std::to_string(cpuSeconds) +
                       " s of processor time (does the file make Assimp loop?)");
    throw SceneError(path + ": the importer crashed on this file (signal " + std::to_string(run.signal) + ")");
  }
  if (report.empty())
    throw SceneError(path + ": the importer ended without a result (exit status " +
                     std::to_string(run.end == SpawnResult::End::Exited ? run.exitCode : -1) + ")");
  if (report[0] == 'E') throw SceneError(report.substr(1));
  return report.substr(1);
}

}  // namespace zbuf
