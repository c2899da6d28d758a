// The machine a measurement ran on. See machine_info.h.
#include "renderer/io/machine_info.h"

#include <fstream>
#include <iterator>
#include <sstream>

#include <sys/utsname.h>
#include <unistd.h>

namespace zbuf {
namespace {

// The value of "key : value" when the line's key is `key`, else nothing.
bool field(const std::string& line, const char* key, std::string& value) {
  const std::size_t colon = line.find(':');
  if (colon == std::string::npos) return false;
  std::string name = line.substr(0, colon);
  name.erase(name.find_last_not_of(" \t") + 1);
  if (name != key) return false;
  const std::size_t start = line.find_first_not_of(" \t", colon + 1);
  value = start == std::string::npos ? "" : line.substr(start);
  return true;
}

int number(const std::string& text) {
  try {
    return std::stoi(text);
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

std::string MachineInfo::describe() const {
  return cpu + ", " + std::to_string(cpus) + " CPU" + (cpus == 1 ? "" : "s") + ", " + kernel;
}

std::string MachineInfo::details() const {
  std::string s;
  if (family >= 0) {
    s += "family " + std::to_string(family) + " model " + std::to_string(model) + " stepping " + std::to_string(stepping);
    if (!vendor.empty()) s += " (" + vendor + ")";
    s += "; ";
  }
  if (features.empty()) s += "no AVX2 or AVX-512";
  for (std::size_t i = 0; i < features.size(); ++i) s += (i ? " " : "") + features[i];
  s += "; clock source " + (clockSource.empty() ? std::string("unknown") : clockSource);
  return s;
}

MachineInfo thisMachine() {
  MachineInfo m;
  m.cpu = "unknown";
  std::ifstream in("/proc/cpuinfo");
  // The first processor's block: every core of a machine reports the same part.
  for (std::string line, value; std::getline(in, line) && !line.empty();) {
    if (field(line, "model name", value)) {
      m.cpu = value;
    } else if (field(line, "vendor_id", value)) {
      m.vendor = value;
    } else if (field(line, "cpu family", value)) {
      m.family = number(value);
    } else if (field(line, "model", value)) {
      m.model = number(value);
    } else if (field(line, "stepping", value)) {
      m.stepping = number(value);
    } else if (field(line, "flags", value)) {
      std::istringstream words(value);
      std::vector<std::string> flags{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
      for (const char* f : kFeatures)
        for (const std::string& flag : flags)
          if (flag == f) m.features.push_back(f);
    }
  }
  m.cpus = int(::sysconf(_SC_NPROCESSORS_ONLN));
  struct utsname u {};
  if (::uname(&u) == 0) {
    m.kernel = std::string(u.sysname) + " " + u.release;
    m.host = u.nodename;
  }
  std::ifstream clock("/sys/devices/system/clocksource/clocksource0/current_clocksource");
  std::getline(clock, m.clockSource);
  return m;
}

}  // namespace zbuf
