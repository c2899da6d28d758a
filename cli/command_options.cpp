// See command_options.h.
#include "cli/command_options.h"

#include <stdexcept>

namespace zbuf::cli {

LoadedSource loadAnySource(const std::string& name, const std::string& legacyLayout, const LimitOptions& limits) {
  if (!BinaryLayout::parse(legacyLayout))
    throw UsageError("--binary-layout: expected be32, le32, be64 or le64, found '" + legacyLayout + "'");
  SceneLoadSettings settings;
  settings.binaryLayout = legacyLayout;
  limits.applyTo(settings);
  return readSceneSource(name, settings.loadOptions());
}

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t endK = 0, endN = 0;
    k = std::stoi(text.substr(0, slash), &endK);
    n = std::stoi(text.substr(slash + 1), &endN);
    if (endK != slash || endN != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw UsageError("--shard: expected K/N such as 2/4, found '" + text + "'");
  }
  if (k == 0 && n >= 1)
    throw UsageError("--shard: shards count from 1 to N, found '" + text + "' (a Slurm array is submitted as --array=1-N)");
  if (n < 1 || k < 1 || k > n) throw UsageError("--shard: expected 1 <= K <= N, found '" + text + "'");
  return {k, n};
}

}  // namespace zbuf::cli
