// A run's candidates from a roster file. See roster.h.
#include "harness/roster.h"

#include <fstream>
#include <map>
#include <sstream>

#include "renderer/scene/printable.h"

namespace zbuf {

std::vector<Candidate> readRoster(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RosterError(printable(path) + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  if (text.size() > (std::size_t(16) << 20)) throw RosterError(printable(path) + ": larger than 16 MiB: not a roster");
  std::vector<Candidate> out;
  std::map<std::string, std::size_t> lineOf;  // label -> the line that gave it
  std::size_t start = 0, lineNo = 0;
  while (start < text.size()) {
    ++lineNo;
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string at = printable(path) + ":" + std::to_string(lineNo) + ":";
    if (const std::size_t nul = line.find('\0'); nul != std::string::npos)
      throw RosterError(at + std::to_string(nul + 1) + ": a NUL byte: a roster is text");
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::size_t labelEnd = line.find_first_of(" \t", first);
    const std::string label = line.substr(first, labelEnd - first);
    const std::size_t command = labelEnd == std::string::npos ? std::string::npos : line.find_first_not_of(" \t", labelEnd);
    if (command == std::string::npos)
      throw RosterError(at + std::to_string(first + 1) + ": expected a label and a command, found only '" +
                        printable(label) + "'");
    if (const auto [it, fresh] = lineOf.emplace(label, lineNo); !fresh)
      throw RosterError(at + std::to_string(first + 1) + ": the label '" + printable(label) + "' is taken by line " +
                        std::to_string(it->second));
    std::string cmd = line.substr(command);
    while (!cmd.empty() && (cmd.back() == ' ' || cmd.back() == '\t')) cmd.pop_back();
    out.push_back({label, cmd, {}});
  }
  if (out.empty()) throw RosterError(printable(path) + ": names no candidate (LABEL COMMAND, a line each)");
  return out;
}

std::vector<Candidate> shardCandidates(const std::vector<Candidate>& all, int k, int n) {
  std::vector<Candidate> out;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (int(i % std::size_t(n)) == k - 1) out.push_back(all[i]);
  return out;
}

}  // namespace zbuf
