// Stage: scene. Assimp meshes to the scene model. See assimp_mesh.h.
#include "renderer/scene/assimp_mesh.h"
#include "renderer/scene/assimp_sandbox.h"
#include "renderer/scene/gltf_hierarchy.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <new>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "renderer/scene/composer.h"
#include "renderer/scene/load_scene.h"

namespace zbuf {
namespace {

// How long the importer may take: 10 s plus 2 s per MiB, at most 300 s. Every file of
// assimp-testmodels imports in well under 10 s; a 382-byte PLY found by fuzz_assimp loops
// inside Assimp until it is stopped, and a flat 300 s made zbuf look hung for five minutes.
unsigned importSeconds(std::uintmax_t fileBytes) {
  const std::uintmax_t mib = (fileBytes + (1u << 20) - 1) >> 20;
  return unsigned(std::min<std::uintmax_t>(300, 10 + 2 * mib));
}

// AddressSanitizer reserves terabytes of address space for its shadow memory, so an
// address-space limit makes every import fail under it; there the parent watches the child's
// resident memory instead (below), which works for any build.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// What the importer may use beyond what the process already has: 512 MiB plus 32 times the
// file's size (Assimp's own structures for a real mesh take a few times its text; a file
// whose counts lie fills memory instead, and a cap near the machine's size let a 150-byte
// OFF file take 50 s and 7.5 GB), and never more than half the machine's memory.
rlim_t importMemoryAllowance(std::uintmax_t fileBytes) {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  const rlim_t half = pages > 0 && pageSize > 0 ? rlim_t(pages) * rlim_t(pageSize) / 2 : rlim_t(8) << 30;
  const rlim_t wanted = (rlim_t(512) << 20) + rlim_t(std::min<std::uintmax_t>(fileBytes, std::uintmax_t(1) << 40)) * 32;
  return std::min(half, wanted);
}

// A process's virtual and resident memory in bytes (zeros when it cannot be read).
struct MemoryUse {
  std::uint64_t virtualBytes = 0, residentBytes = 0;
};
MemoryUse memoryUse(pid_t pid) {
  char path[64];
  std::snprintf(path, sizeof path, "/proc/%d/statm", int(pid));
  std::FILE* f = std::fopen(path, "r");
  if (!f) return {};
  unsigned long long size = 0, resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  const std::uint64_t page = std::uint64_t(::sysconf(_SC_PAGESIZE));
  return n == 2 ? MemoryUse{size * page, resident * page} : MemoryUse{};
}

// The child's report: 'S' and the scene as Composer binary, or 'E' and a message.
void writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n <= 0) return;
    bytes.remove_prefix(std::size_t(n));
  }
}

}  // namespace

// Assimp runs in a child process with an address-space limit and an alarm: some files make
// it allocate without bound (assimp-testmodels' invalid/OutOfMemory.off asks for 35 billion
// vertices) or could crash it, and neither may take the user's process down or hang it.
std::string runImporterSandboxed(const std::string& path, const std::function<std::string()>& work) {
  int fds[2];
  if (::pipe(fds) != 0) return work();
  // The child starts with the parent's mappings (libraries, thread stacks, the scene so far):
  // the caps are what it has at the fork plus the allowance.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::uintmax_t fileBytes = ec ? 0 : size;
  const rlim_t allowance = importMemoryAllowance(fileBytes);
  const unsigned seconds = importSeconds(fileBytes);
  const MemoryUse before = memoryUse(::getpid());
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    return work();
  }
  if (pid == 0) {
    ::close(fds[0]);
    if (!kAddressSanitizer) {
      const rlim_t cap = rlim_t(before.virtualBytes) + allowance;
      const rlimit limit{cap, cap};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    // A crash in the importer, or the alarm, ends the child by its signal, which the parent
    // reports; no handler inherited from the parent (a sanitizer's, a fuzzer's, an embedding
    // program's SIGALRM) runs in its place.
    for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM}) std::signal(sig, SIG_DFL);
    ::alarm(seconds);
    std::string report;
    try {
      report = "S";
      report += work();  // not "S" + work(): gcc 12 warns (-Wrestrict, a false positive) on that
    } catch (const std::bad_alloc&) {
      report = "E" + path + ": the file needs more memory than the importer may use (is it corrupt?)";
    } catch (const std::exception& e) {
      report = std::string("E") + e.what();
    }
    writeAll(fds[1], report);
    ::close(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string report;
  char buf[1 << 16];
  bool overMemory = false;
  for (;;) {
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      if (memoryUse(pid).residentBytes > before.residentBytes + allowance) {
        overMemory = true;
        ::kill(pid, SIGKILL);
        break;
      }
      continue;
    }
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    report.append(buf, std::size_t(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (overMemory)
    throw SceneError(path + ": the file needs more memory than the importer may use (is it corrupt?)");
  if (WIFSIGNALED(status)) {
    if (WTERMSIG(status) == SIGALRM)
      throw SceneError(path + ": the importer took longer than " + std::to_string(seconds) + " s");
    throw SceneError(path + ": the importer crashed on this file (signal " + std::to_string(WTERMSIG(status)) + ")");
  }
  if (report.empty()) throw SceneError(path + ": the importer ended without a result");
  if (report[0] == 'E') throw SceneError(report.substr(1));
  return report.substr(1);
}

Scene loadAssimpScene(const std::string& path) { return flatten(importAssimpHierarchy(path)).scene; }

}  // namespace zbuf
