// What a measurement ran on (stage: io, used by the benchmarks and the history of runs): the
// processor's model name, family and count, the instruction sets the kernels use, the
// operating system's kernel, its clock source and the host. Timings mean little without them:
// two machines of one cluster can differ (AVX-512 and AVX2 parts), and a virtual machine's
// clock source (kvm-clock, hyperv, tsc) changes what a timer read costs.
#pragma once

#include <string>
#include <vector>

namespace zbuf {

struct MachineInfo {
  std::string cpu;     // "AMD EPYC 9R45 96-Core Processor" (/proc/cpuinfo), or "unknown"
  int cpus = 0;        // online processors
  std::string kernel;  // "Linux 6.18.44" (uname)
  std::string host;
  std::string vendor;                 // "AuthenticAMD", or empty
  int family = -1, model = -1, stepping = -1;  // -1 where /proc/cpuinfo has none (not x86)
  std::vector<std::string> features;  // of kFeatures, those the processor has, in that order
  std::string clockSource;            // "kvm-clock" (/sys/devices/system/clocksource), or empty
  // "AMD EPYC 9R45 96-Core Processor, 2 CPUs, Linux 6.18.44": the key the history groups
  // runs by, so it keeps the fields it always had.
  std::string describe() const;
  // "family 26 model 2 stepping 0 (AuthenticAMD); avx2 fma bmi2 avx512f ...; clock source
  // kvm-clock": the rest, for a reader comparing two machines.
  std::string details() const;
};

// The instruction sets that decide which pass kernel runs (x86-64-v3: AVX2, FMA, BMI2;
// x86-64-v4: AVX-512 F, DQ, BW, VL), by their /proc/cpuinfo names.
inline constexpr const char* kFeatures[] = {"avx2", "fma", "bmi2", "avx512f", "avx512dq", "avx512bw", "avx512vl"};

MachineInfo thisMachine();

}  // namespace zbuf
