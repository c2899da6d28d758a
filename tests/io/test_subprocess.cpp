// runProcess (renderer/io/subprocess.h): what a child prints is kept up to its cap, a time
// limit stops the child and what it started, a signal is told apart from an exit status, and a
// program that cannot start is said to be so, never thrown.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include <unistd.h>

#include "renderer/io/subprocess.h"

using namespace zbuf;

namespace {

SpawnOptions sh(const std::string& script) {
  SpawnOptions o;
  o.argv = {"/bin/sh", "-c", script};
  return o;
}

// Running, not a zombie waiting for a parent (here init may be slow to reap it, or never).
bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const std::size_t close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

}  // namespace

TEST_CASE("a child's exit status, output and errors come back apart", "[io][subprocess]") {
  const SpawnResult r = runProcess(sh("echo out; echo err >&2; exit 3"));
  CHECK(r.end == SpawnResult::End::Exited);
  CHECK(r.exitCode == 3);
  CHECK(r.output == "out\n");
  CHECK(r.errors == "err\n");
  CHECK_FALSE(r.succeeded());
  CHECK(r.describe() == "exit status 3");
  // Arguments reach it as they are: no shell splits them.
  SpawnOptions o = sh("printf '%s|' \"$@\"");
  o.argv.insert(o.argv.end(), {"sh", "a b", "'c'", "$HOME"});
  CHECK(runProcess(o).output == "a b|'c'|$HOME|");
}

TEST_CASE("a child's standard input is empty and its output goes to a log up to the cap", "[io][subprocess]") {
  const std::string log = (std::filesystem::temp_directory_path() / ("zbuf-subprocess-" + std::to_string(::getpid()))).string();
  SpawnOptions o = sh("cat; head -c 3000000 /dev/zero; echo tail >&2");
  o.logFile = log;
  o.outputCap = 100000;
  const SpawnResult r = runProcess(o);
  CHECK(r.succeeded());
  CHECK(r.truncated);
  CHECK(r.outputBytes == 3000005);  // all it wrote, both streams, counted
  CHECK(std::filesystem::file_size(log) == 100000);
  std::filesystem::remove(log);
  // In memory, each stream has its own cap.
  o.logFile.clear();
  const SpawnResult m = runProcess(o);
  CHECK(m.output.size() == 100000);
  CHECK(m.errors == "tail\n");
}

TEST_CASE("a time limit stops the child and what it started, and says so", "[io][subprocess]") {
  const std::string pidFile =
      (std::filesystem::temp_directory_path() / ("zbuf-subprocess-pid-" + std::to_string(::getpid()))).string();
  SpawnOptions o = sh("sleep 60 & echo $! > " + pidFile + "; wait");
  o.timeoutSeconds = 0.5;
  const auto t0 = std::chrono::steady_clock::now();
  const SpawnResult r = runProcess(o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.end == SpawnResult::End::TimedOut);
  CHECK(r.describe() == "stopped at the time limit");
  CHECK(s < 10);  // not the sleep's minute (how long exactly is the machine's business)
  pid_t grandchild = 0;
  std::ifstream(pidFile) >> grandchild;
  std::filesystem::remove(pidFile);
  REQUIRE(grandchild > 0);
  for (int i = 0; i < 100 && alive(grandchild); ++i) ::usleep(10000);
  CHECK_FALSE(alive(grandchild));
}

TEST_CASE("a child killed by a signal is not taken for one that exited with 128 + N", "[io][subprocess]") {
  const SpawnResult killed = runProcess(sh("kill -SEGV $$"));
  CHECK(killed.end == SpawnResult::End::Signalled);
  CHECK(killed.signal == SIGSEGV);
  CHECK(killed.describe().starts_with("killed by signal 11"));
  const SpawnResult exited = runProcess(sh("exit 139"));
  CHECK(exited.end == SpawnResult::End::Exited);
  CHECK(exited.exitCode == 139);
}

TEST_CASE("a watcher that says stop stops the child", "[io][subprocess]") {
  SpawnOptions o = sh("sleep 60");
  int calls = 0;
  o.keepGoing = [&](pid_t) { return ++calls < 3; };
  const SpawnResult r = runProcess(o);
  CHECK(r.end == SpawnResult::End::Stopped);
  CHECK(calls == 3);
}

TEST_CASE("a program that cannot start is reported, not thrown", "[io][subprocess]") {
  SpawnOptions o;
  o.argv = {"/no/such/program"};
  const SpawnResult r = runProcess(o);
  CHECK(r.end == SpawnResult::End::NotStarted);
  CHECK(r.describe().find("/no/such/program") != std::string::npos);
  o.argv.clear();
  CHECK(runProcess(o).end == SpawnResult::End::NotStarted);
  o.argv = {"sh", "-c", "exit 0"};  // a bare name is looked up on PATH
  CHECK(runProcess(o).succeeded());
}

TEST_CASE("a log kept head and tail says how much of its middle was cut", "[io][subprocess]") {
  const std::string log = (std::filesystem::temp_directory_path() / ("zbuf-subprocess-ht-" + std::to_string(::getpid()))).string();
  // 3 MB of 'a', then the line that says why it failed.
  SpawnOptions o = sh("head -c 3000000 /dev/zero | tr '\\0' a; echo; echo 'the reason' >&2; exit 4");
  o.logFile = log;
  o.outputCap = 100000;
  o.keepHeadAndTail = true;
  const SpawnResult r = runProcess(o);
  CHECK(r.exitCode == 4);
  CHECK(r.truncated);
  std::ifstream in(log, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(log);
  const std::string cut = "\n[zbuf: " + std::to_string(3000012 - 100000) + " bytes cut here; 3000012 written in all]\n";
  CHECK(text.size() == 100000 + cut.size());
  CHECK(text.substr(0, 75000) == std::string(75000, 'a'));
  CHECK(text.find(cut) == 75000);
  CHECK(text.ends_with("a\nthe reason\n"));
  // Under the cap nothing is cut, and nothing says so.
  o.outputCap = 1 << 23;
  runProcess(o);
  CHECK(std::filesystem::file_size(log) == 3000012);
  std::filesystem::remove(log);
}

TEST_CASE("a grandchild that left in a session of its own is found and killed by killDescendants", "[io][subprocess]") {
  REQUIRE(becomeSubreaper());
  const std::string pidFile =
      (std::filesystem::temp_directory_path() / ("zbuf-subprocess-setsid-" + std::to_string(::getpid()))).string();
  // The child starts a daemon in a new session (out of its group) and exits at once.
  SpawnOptions o = sh("setsid sh -c 'echo $$ > " + pidFile + "; exec sleep 60' </dev/null >/dev/null 2>&1 & sleep 0.3");
  CHECK(runProcess(o).succeeded());
  pid_t daemon = 0;
  for (int i = 0; i < 100 && daemon == 0; ++i, ::usleep(10000)) std::ifstream(pidFile) >> daemon;
  std::filesystem::remove(pidFile);
  REQUIRE(daemon > 0);
  CHECK(alive(daemon));  // the group kill at the child's exit did not reach it
  CHECK(killDescendants() >= 1);
  for (int i = 0; i < 100 && alive(daemon); ++i) ::usleep(10000);
  CHECK_FALSE(alive(daemon));
  CHECK(killDescendants() == 0);
}
