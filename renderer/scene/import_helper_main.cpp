// Stage: scene. zbuf-import, the import helper (assimp_sandbox.h): started by a zbuf program
// as `zbuf-import MEMORY_BYTES CPU_SECONDS FILE`, it caps itself, imports FILE through Assimp
// and writes the report (assimp_import.h importReport) to its standard output. Not a command
// for people: it lives beside zbuf's modules, not on PATH.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <unistd.h>

#include "renderer/scene/assimp_import.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "zbuf-import: zbuf's import helper; zbuf runs it as: "
                         "zbuf-import MEMORY_BYTES CPU_SECONDS FILE\n");
    return 2;
  }
  char* end = nullptr;
  const unsigned long long allowance = std::strtoull(argv[1], &end, 10);
  const bool allowanceOk = *argv[1] && !*end;
  const unsigned long seconds = std::strtoul(argv[2], &end, 10);
  if (!allowanceOk || !*argv[2] || *end || seconds == 0 || seconds > 86400) {
    std::fprintf(stderr, "zbuf-import: expected a byte count and a number of seconds, found '%s' '%s'\n", argv[1],
                 argv[2]);
    return 2;
  }
  zbuf::limitImportProcess(allowance, unsigned(seconds));
  const std::string text = zbuf::importReport(argv[3]);
  std::string_view report = text;
  while (!report.empty()) {
    const ssize_t n = ::write(1, report.data(), report.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(1);
    report.remove_prefix(std::size_t(n));
  }
  // _exit: Assimp's and the system libraries' allocations are the process's to drop; leak
  // checking belongs to the programs that keep running.
  ::_exit(0);
}
