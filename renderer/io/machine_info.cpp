// The machine a measurement ran on. See machine_info.h.
#include "renderer/io/machine_info.h"

#include <fstream>

#include <sys/utsname.h>
#include <unistd.h>

namespace zbuf {

std::string MachineInfo::describe() const {
  return cpu + ", " + std::to_string(cpus) + " CPU" + (cpus == 1 ? "" : "s") + ", " + kernel;
}

MachineInfo thisMachine() {
  MachineInfo m;
  m.cpu = "unknown";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    m.cpu = line.substr(line.find_first_not_of(" \t", colon + 1));
    break;
  }
  m.cpus = int(::sysconf(_SC_NPROCESSORS_ONLN));
  struct utsname u {};
  if (::uname(&u) == 0) {
    m.kernel = std::string(u.sysname) + " " + u.release;
    m.host = u.nodename;
  }
  return m;
}

}  // namespace zbuf
