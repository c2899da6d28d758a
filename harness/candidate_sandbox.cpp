// The candidate's sandbox. See candidate_sandbox.h.
#include "harness/candidate_sandbox.h"

#include <cmath>

#include "renderer/io/subprocess.h"
#include "renderer/scene/printable.h"

namespace zbuf {
namespace {

// bubblewrap's options: the system read-only, a private /dev, /proc and /tmp, no network and
// no other namespace shared, the scratch folder writable, the hidden folders empty; it ends
// with the run (--die-with-parent) and cannot reach the terminal (--new-session).
std::vector<std::string> bubblewrapOptions(const std::vector<std::string>& hidden, const std::string& work,
                                           const std::string& programFolder = "") {
  std::vector<std::string> a{"bwrap", "--ro-bind", "/", "/", "--dev", "/dev", "--proc", "/proc", "--tmpfs", "/tmp"};
  // The program's folder, then the hidden ones over it: a run folder inside the folder the
  // program came from stays hidden.
  if (!programFolder.empty()) a.insert(a.end(), {"--ro-bind", programFolder, programFolder});
  for (const std::string& h : hidden) a.insert(a.end(), {"--tmpfs", h});
  if (!work.empty()) a.insert(a.end(), {"--bind", work, work, "--chdir", work});
  a.insert(a.end(), {"--unshare-all", "--die-with-parent", "--new-session", "--setenv", "TMPDIR", "/tmp", "--"});
  return a;
}

std::string firstLine(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return printable(line.substr(0, 200));
}

}  // namespace

std::vector<std::string> Sandbox::wrap(const std::vector<std::string>& argv, const std::string& work,
                                       const std::string& programFolder) const {
  std::vector<std::string> out;
  if (limits)
    out = {"prlimit", "--as=" + std::to_string(request.memoryBytes),
           "--cpu=" + std::to_string(std::uint64_t(std::ceil(request.cpuSeconds)) + 1), "--"};
  if (bubblewrap) {
    const std::vector<std::string> b = bubblewrapOptions(request.hidden, work, programFolder);
    out.insert(out.end(), b.begin(), b.end());
  }
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

Sandbox makeSandbox(const SandboxRequest& request) {
  Sandbox s;
  s.request = request;
  SpawnOptions probe;
  probe.timeoutSeconds = 20;
  probe.argv = bubblewrapOptions({}, "");
  probe.argv.push_back("/bin/true");
  const SpawnResult b = runProcess(probe);
  s.bubblewrap = b.succeeded();
  probe.argv = {"prlimit", "--as=" + std::to_string(request.memoryBytes), "--", "/bin/true"};
  s.limits = runProcess(probe).succeeded();
  const std::string mib = std::to_string(request.memoryBytes >> 20) + " MiB";
  if (s.bubblewrap) {
    s.gives.push_back("bubblewrap: a read-only view of the system, private /tmp, /dev and /proc, no network, "
                      "its own process and IPC namespaces, no terminal");
    for (const std::string& h : request.hidden) s.gives.push_back("hidden: " + printable(h));
  } else {
    const std::string why = b.end == SpawnResult::End::NotStarted
                                ? "bubblewrap is not installed (Debian package bubblewrap)"
                                : "bubblewrap cannot make its namespaces here (" +
                                      firstLine(b.errors.empty() ? b.describe() : b.errors) + ")";
    s.lacks.push_back("no sandbox: " + why + ": candidates see the system and the network as the grader does, "
                      "write where the grader may, and share /tmp");
  }
  if (s.limits) s.gives.push_back("limits: " + mib + " of address space and " +
                                  std::to_string(std::uint64_t(std::ceil(request.cpuSeconds)) + 1) +
                                  " s of processor time per process (prlimit)");
  else s.lacks.push_back("no memory or processor limit: util-linux's prlimit is not here");
  s.lacks.push_back("no limit on the number of processes a candidate starts (the time limit ends them all)");
  return s;
}

}  // namespace zbuf
