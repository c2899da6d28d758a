// What a measurement ran on (stage: io, used by the benchmarks and the history of runs): the
// processor's model name and count, the kernel, the host. Timings mean little without them,
// and two machines of one cluster can differ (AVX-512 and AVX2 parts).
#pragma once

#include <string>

namespace zbuf {

struct MachineInfo {
  std::string cpu;     // "AMD EPYC 9R45 96-Core Processor" (/proc/cpuinfo), or "unknown"
  int cpus = 0;        // online processors
  std::string kernel;  // "Linux 6.18.44" (uname)
  std::string host;
  // "AMD EPYC 9R45 96-Core Processor, 2 CPUs, Linux 6.18.44".
  std::string describe() const;
};

MachineInfo thisMachine();

}  // namespace zbuf
