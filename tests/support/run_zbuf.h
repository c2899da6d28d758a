// Running the zbuf executable (ZBUF_EXE) from a test as a user runs it: a shell word list of
// arguments in, the exit status and what it wrote to stderr out.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace zbuf::test {

struct Run {
  int status;
  std::string err;
};

// A folder for this suite's files, shared by its test cases.
inline std::filesystem::path outDir() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "zbuf-cli-test";
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs zbuf with `args` (a shell word list), capturing stderr; stdout goes to `out` (a file)
// when given, else nowhere.
inline Run runZbuf(const std::string& args, const std::string& out = "/dev/null") {
  // One file per call and process: CTest runs the test cases of a suite in parallel.
  static int calls = 0;
  const std::filesystem::path errFile =
      outDir() / ("stderr-" + std::to_string(::getpid()) + "-" + std::to_string(calls++) + ".txt");
  const std::string cmd = std::string("'") + ZBUF_EXE + "' " + args + " 2> '" + errFile.string() + "' > '" + out + "'";
  const int raw = std::system(cmd.c_str());
  std::ifstream in(errFile);
  std::stringstream ss;
  ss << in.rdbuf();
  in.close();
  std::filesystem::remove(errFile);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str()};
}

// A file's text ("" when it cannot be read).
inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A path as one shell word (for runZbuf's arguments).
inline std::string quoted(const std::filesystem::path& p) {
  std::string s(1, '\'');  // built in steps: gcc 12's -Wrestrict misreads "'" + s + "'"
  s += p.string();
  s += '\'';
  return s;
}

}  // namespace zbuf::test
