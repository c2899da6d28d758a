// Suites on disk and candidates, as a grader drives them: `zbuf suite add` writes cases,
// `zbuf suite check` names every mistake, and `zbuf conform --suite ... --candidate CMD`
// judges renderers that are wrong on purpose (wrappers around `zbuf render`), each failing
// the cases it should with the class or reason it should.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/run_zbuf.h"

namespace fs = std::filesystem;
using zbuf::test::outDir;
using zbuf::test::runZbuf;

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quoted(const fs::path& p) {
  std::string s(1, '\'');  // built in steps: gcc 12's -Wrestrict misreads "'" + s + "'"
  s += p.string();
  s += '\'';
  return s;
}

#ifdef ZBUF_HAVE_REFERENCE
// A small suite made with `zbuf suite add`: a perspective view that the sliders turn, and a
// window-space case that they do not.
fs::path graderSuite() {
  static const fs::path suite = [] {
    const fs::path dir = outDir() / ("grader-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    REQUIRE(runZbuf("suite add " + quoted(dir / "view" / "turnable") +
                    " random:2000:seed=4:size=0.15 --size 160x120 --rx 5 --note 'a view the sliders turn'")
                .status == 0);
    REQUIRE(runZbuf("suite add " + quoted(dir / "window" / "strips") +
                    " pattern:strips --projection clip-space --size 256x192 --note 'window space'")
                .status == 0);
    return dir;
  }();
  return suite;
}

// A wrapper around `zbuf render` that does `body` to the arguments first (bash, "$@").
fs::path wrapper(const std::string& name, const std::string& body) {
  const fs::path file = outDir() / ("candidate-" + name + "-" + std::to_string(::getpid()) + ".sh");
  std::ofstream(file) << "#!/bin/bash\nset -e\nZBUF='" << ZBUF_EXE << "'\n" << body << "\n";
  fs::permissions(file, fs::perms::owner_all);
  return file;
}

// Changes the value after OPTION with an awk expression of v, or appends OPTION DEFAULT.
std::string editOption(const std::string& option, const std::string& expression, const std::string& fallback) {
  return "args=(); seen=0\nwhile [ $# -gt 0 ]; do\n  if [ \"$1\" = " + option +
         " ]; then args+=(" + option + " \"$(awk -v v=\"$2\" 'BEGIN{print " + expression +
         "}')\"); seen=1; shift 2; continue; fi\n  args+=(\"$1\"); shift\ndone\n[ $seen = 1 ] || args+=(" + option + " " +
         fallback + ")\nexec \"$ZBUF\" render \"${args[@]}\"";
}

struct Verdicts {
  int status;
  std::map<std::string, nlohmann::json> byCase;  // "case|renderer" -> outcome (the last, for zbuf's formats)
  std::vector<nlohmann::json> all;
  std::string summary;
};

Verdicts conform(const std::string& args, const std::string& name) {
  const fs::path out = outDir() / ("conform-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const fs::path stdoutFile = out.string() + ".txt";
  Verdicts v;
  v.status = runZbuf("conform --suite " + quoted(graderSuite()) + " --out " + quoted(out) + " " + args,
                     stdoutFile.string()).status;
  v.summary = readText(stdoutFile);
  std::ifstream in(out / "results.json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  for (const auto& o : doc["outcomes"]) v.all.push_back(o);
  for (const auto& o : doc["outcomes"]) v.byCase[o["case"].get<std::string>() + "|" + o["renderer"].get<std::string>()] = o;
  return v;
}
#endif

}  // namespace

TEST_CASE("zbuf suite check names the file and place of every mistake and exits 2", "[cli][suite][errors]") {
  const fs::path dir = outDir() / ("bad-suite-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "fam");
  std::ofstream(dir / "fam" / "a.json") << "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"view\": [\"--fovv\", \"3\"]}\n";
  std::ofstream(dir / "fam" / "b.json") << "{\"zbuf-case\": 1,\n \"scene\": \"missing.sc\"}\n";
  std::ofstream(dir / "fam" / "c.json") << "{\"zbuf-case\": 1, \"scene\": \"random:10\", \"view\": [\"--size\", \"20x20\"]}\n";
  const zbuf::test::Run r = runZbuf("suite check " + quoted(dir));
  CHECK(r.status == 2);
  CAPTURE(r.err);
  CHECK(r.err.find((dir / "fam" / "a.json").string() + ":3:11: view: not an option of zbuf render: '--fovv'\n") !=
        std::string::npos);
  CHECK(r.err.find((dir / "fam" / "b.json").string() + ":2:2: ") != std::string::npos);
  CHECK(r.err.find("2 mistakes") != std::string::npos);
#ifdef ZBUF_HAVE_REFERENCE
  // zbuf conform refuses a suite whose files do not read, before it runs anything.
  std::ofstream(dir / "fam" / "d.json") << "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"veiw\": []}\n";
  const zbuf::test::Run refused = runZbuf("conform --suite " + quoted(dir) + " --out " + quoted(dir / "out"));
  CHECK(refused.status == 2);
  CHECK(refused.err == "zbuf: " + (dir / "fam" / "d.json").string() + ":3:2: unknown field 'veiw' (known: bars, camera, "
                                   "depth_formats, drivers, name, note, scene, tags, view, visibility, weight, "
                                   "zbuf-case)\n");
  fs::remove(dir / "fam" / "d.json");
#endif
  fs::remove(dir / "fam" / "a.json"), fs::remove(dir / "fam" / "b.json");
  CHECK(runZbuf("suite check " + quoted(dir)).status == 0);
  // The bundled suite is good.
  CHECK(runZbuf("suite check '" + std::string(ZBUF_SOURCE_DIR) + "/suites/bundled'").status == 0);
}

TEST_CASE("zbuf suite add refuses a bad view, an existing case and a depth format, each in one line", "[cli][suite][errors]") {
  const fs::path dir = outDir() / ("add-errors-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const zbuf::test::Run bad = runZbuf("suite add " + quoted(dir / "x") + " random:10 --d1 1 --d2 5");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("d2 must be less than 2*d1") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "x.json"));
  CHECK(runZbuf("suite add " + quoted(dir / "x") + " random:10 --depth-format f32").status == 2);
  REQUIRE(runZbuf("suite add " + quoted(dir / "x") + " random:10").status == 0);
  const zbuf::test::Run again = runZbuf("suite add " + quoted(dir / "x") + " random:10");
  CHECK(again.status == 2);
  CHECK(again.err.find("exists already") != std::string::npos);
  CHECK(runZbuf("suite add " + quoted(dir / "x") + " random:10 --size 20x20 --force").status == 0);
  CHECK(readText(dir / "x.json").find("20x20") != std::string::npos);
}

#ifdef ZBUF_HAVE_REFERENCE
TEST_CASE("a case written by suite add gets the verdict zbuf compare gives the same view", "[cli][suite][conformance]") {
  const Verdicts v = conform("--driver llvmpipe --filter view/turnable", "roundtrip");
  CHECK(v.status == 0);
  REQUIRE(v.all.size() == 2);  // z24 and f32 are both judged
  // The same view, rendered by hand and compared without the suite.
  const fs::path dir = outDir() / ("roundtrip-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string view = "random:2000:seed=4:size=0.15 --size 160x120 --rx 5";
  REQUIRE(runZbuf("render " + view + " -o " + quoted(dir / "zbuf.png")).status == 0);
  REQUIRE(runZbuf("reference " + view + " -o " + quoted(dir / "gl.png")).status == 0);
  const int compared = runZbuf("compare " + quoted(dir / "zbuf.png") + " " + quoted(dir / "gl.png")).status;
  CHECK(compared == 0);
  for (const nlohmann::json& o : v.all) {
    CAPTURE(o["depth_format"], o["verdict"]);
    CHECK(o["passed"] == (compared == 0));
    if (o["depth_format"] == "z24") CHECK(o["matching"] == o["pixels"]);
  }
}

TEST_CASE("candidates that are wrong on purpose fail the cases they should, with the reason they should",
          "[cli][suite][candidate]") {
  SECTION("passing the arguments through passes everything") {
    const Verdicts v = conform("--candidate " + quoted(wrapper("pass", "exec \"$ZBUF\" render \"$@\"")), "pass");
    CHECK(v.status == 0);
    REQUIRE(v.byCase.size() == 2);
    for (const auto& [key, o] : v.byCase) CHECK(o["passed"] == true);
    CHECK(v.summary.find("2 of 2 passed (100%)") != std::string::npos);
  }
  SECTION("a view turned by a quarter of a degree fails the view, not the window-space case") {
    const Verdicts v = conform("--candidate " + quoted(wrapper("turned", editOption("--ry", "v + 0.25", "0.25"))), "turned");
    CHECK(v.status == 1);
    const nlohmann::json& turned = v.byCase.at("view/turnable|candidate-turned-" + std::to_string(::getpid()) + ".sh");
    CHECK(turned["passed"] == false);
    CHECK(turned["missing"].get<int>() + turned["extra"].get<int>() + turned["wrong"].get<int>() > 0);
    CHECK(v.byCase.at("window/strips|candidate-turned-" + std::to_string(::getpid()) + ".sh")["passed"] == true);
  }
  SECTION("a near plane moved into the scene misses triangles") {
    const Verdicts v = conform("--label near --candidate " + quoted(wrapper("near", editOption("--d2", "v / 3", "1.2"))),
                               "near");
    CHECK(v.status == 1);
    const nlohmann::json& near = v.byCase.at("view/turnable|near");
    CHECK(near["passed"] == false);
    CHECK(near["missing"].get<int>() > 0);
    CHECK(v.byCase.at("window/strips|near")["passed"] == true);
  }
  SECTION("an image of the wrong size fails every case, saying so") {
    const std::string grow =
        "args=()\nwhile [ $# -gt 0 ]; do\n  if [ \"$1\" = --size ]; then w=${2%x*}; h=${2#*x}; args+=(--size "
        "\"$((w + 1))x$h\"); shift 2; continue; fi\n  args+=(\"$1\"); shift\ndone\nexec \"$ZBUF\" render \"${args[@]}\"";
    const Verdicts v = conform("--label wide --candidate " + quoted(wrapper("wide", grow)), "wide");
    CHECK(v.status == 1);
    CHECK(v.byCase.at("view/turnable|wide")["verdict"] == "wrote a 161x120 image, expected 160x120");
    CHECK(v.byCase.at("window/strips|wide")["verdict"] == "wrote a 257x192 image, expected 256x192");
  }
  SECTION("a non-zero exit fails with its status and its last line") {
    const Verdicts v = conform("--label broken --candidate " +
                                   quoted(wrapper("broken", "echo 'broken: cannot read the scene' >&2\nexit 3")),
                               "broken");
    CHECK(v.status == 1);
    for (const auto& [key, o] : v.byCase) {
      CHECK(o["verdict"] == "exited with status 3: broken: cannot read the scene");
      CHECK(o["exit_status"] == 3);
    }
  }
  SECTION("a candidate that never finishes is stopped at the time limit and the run goes on") {
    const auto t0 = std::chrono::steady_clock::now();
    const Verdicts v = conform("--timeout 1 --label stuck --candidate " + quoted(wrapper("stuck", "sleep 60 &\nsleep 60")),
                               "stuck");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(v.status == 1);
    for (const auto& [key, o] : v.byCase) {
      CHECK(o["verdict"] == "stopped after the time limit of 1 s");
      CHECK(o["exit_status"] == -1);
    }
    CHECK(seconds < 30);
  }
}

// Running, not a zombie.
bool alive(const std::string& pidFile) {
  pid_t pid = 0;
  std::ifstream(pidFile) >> pid;
  if (pid <= 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const std::size_t close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

TEST_CASE("hostile candidates each fail with their reason, the run goes on, and every output file is valid",
          "[cli][suite][candidate][hostile]") {
  const std::string tag = std::to_string(::getpid());
  const std::string daemonPid = (outDir() / ("daemon-" + tag + ".pid")).string();
  // The -o path of the arguments, as $out.
  const std::string findOut = "out=\nprev=\nfor a in \"$@\"; do [ \"$prev\" = -o ] && out=$a; prev=$a; done\n";
  const std::vector<std::pair<std::string, std::string>> hostile = {
      {"segv", "kill -SEGV $$"},
      {"exit139", "exit 139"},
      {"noimage", "exit 0"},
      {"notpng", findOut + "echo 'not a picture' > \"$out\""},
      {"loud", "head -c 20000000 /dev/zero | tr '\\0' x\necho\nexec \"$ZBUF\" render \"$@\""},
      {"badbytes", "printf 'bad \\377\\376 \\033[31mred\\033[0m \\a \\302\\233 end\\n' >&2\nexit 5"},
      {"daemon", "setsid sh -c 'echo $$ > " + daemonPid + "; exec sleep 120' </dev/null >/dev/null 2>&1 &\n"
                 "exec \"$ZBUF\" render \"$@\""},
      {"link", findOut + "ln -s /etc/passwd \"$out\""},
  };
  std::string args;
  for (const auto& [name, body] : hostile) args += " --label " + name + " --candidate " + quoted(wrapper(name, body));
  // The grader's own label for zbuf render is theirs: not taken for zbuf itself.
  args += " --label zbuf --candidate '" + std::string(ZBUF_EXE) + " render'";
  const fs::path junit = outDir() / ("hostile-" + tag + ".xml");
  const Verdicts v = conform(args + " --junit " + quoted(junit), "hostile");
  CHECK(v.status == 1);
  REQUIRE(v.all.size() == 2 * (hostile.size() + 1));
  for (const std::string c : {"view/turnable", "window/strips"}) {
    CAPTURE(c);
    const nlohmann::json& segv = v.byCase.at(c + "|segv");
    CHECK(segv["verdict"].get<std::string>().starts_with("killed by signal 11"));
    CHECK(segv["signal"] == 11);
    CHECK(segv["exit_status"] == -1);
    CHECK(v.byCase.at(c + "|exit139")["verdict"] == "exited with status 139");
    CHECK(v.byCase.at(c + "|exit139")["signal"] == 0);
    CHECK(v.byCase.at(c + "|noimage")["verdict"] == "wrote no image (-o)");
    CHECK(v.byCase.at(c + "|notpng")["verdict"].get<std::string>().starts_with("wrote an image that cannot be read"));
    CHECK(v.byCase.at(c + "|link")["verdict"] == "wrote its image as a link, not a file (-o)");
    CHECK(v.byCase.at(c + "|loud")["passed"] == true);  // it prints 20 MB, and draws right
    CHECK(v.byCase.at(c + "|daemon")["passed"] == true);
    CHECK(v.byCase.at(c + "|badbytes")["verdict"] ==
          "exited with status 5: bad \\xff\\xfe \\x1b[31mred\\x1b[0m \\x07 \\xc2\\x9b end");
    CHECK(v.byCase.at(c + "|zbuf")["passed"] == true);
    CHECK(v.byCase.at(c + "|zbuf")["candidate"] == true);
  }
  CHECK(v.summary.find("candidate zbuf: 2 of 2 passed (100%)") != std::string::npos);
  CHECK(v.summary.find('\x1b') == std::string::npos);  // no byte of theirs reaches the terminal raw
  // What it left running in a session of its own was killed when it exited.
  CHECK_FALSE(alive(daemonPid));
  // The 20 MB log is kept head and tail, under its cap, and says how much was cut.
  const fs::path run = outDir() / ("conform-hostile-" + tag);
  const fs::path loudLog = run / "cases" / "view" / "turnable" / "cand-loud.log";
  CHECK(fs::file_size(loudLog) < (1u << 20) + 200);
  CHECK(readText(loudLog).find("bytes cut here") != std::string::npos);
  // The JUnit file and the report are well-formed whatever the candidates printed.
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    CHECK(std::system(("xmllint --noout " + quoted(junit)).c_str()) == 0);
  } else {
    WARN("skipped: xmllint is not installed (Debian libxml2-utils), so the JUnit file's XML is not checked");
  }
  const std::string html = readText(run / "index.html");
  CHECK(html.find('\x1b') == std::string::npos);
  CHECK(html.find("\xff") == std::string::npos);
}

TEST_CASE("with --sandbox a candidate sees a read-only system, an empty /tmp and run folder, no network, and "
          "its memory is limited, or the run says what it lacks", "[cli][suite][candidate][sandbox]") {
  const std::string tag = std::to_string(::getpid());
  const fs::path secret = fs::temp_directory_path() / ("zbuf-secret-" + tag);
  std::ofstream(secret) << "the answer\n";
  const fs::path out = outDir() / ("conform-sandbox-" + tag);
  const std::string probe =
      "echo \"secret: $(cat " + quoted(secret) + " 2>/dev/null || echo unseen)\"\n"
      "echo \"run folder: $(ls " + quoted(out) + " 2>/dev/null | wc -l)\"\n"
      "touch /var/tmp/zbuf-probe-" + tag + " 2>/dev/null && echo 'system: writable' || echo 'system: read-only'\n"
      "echo \"network: $(tail -n +3 /proc/net/dev | cut -d: -f1 | tr -d ' ' | tr '\\n' ' ')\"\n"
      "exit 0";
  // A shell string of 300 MB, past a 256 MiB address space.
  const std::string hog = "x=$(head -c 300000000 /dev/zero | tr '\\0' a)\necho \"${#x} bytes held\"";
  const std::string args = "--sandbox --memory-limit 256 --filter window/strips --candidate " +
                           quoted(wrapper("probe", probe)) + " --label probe --candidate " +
                           quoted(wrapper("hog", hog)) + " --label hog --candidate " +
                           quoted(wrapper("segv-sandboxed", "kill -SEGV $$")) + " --label segv";
  const Verdicts v = conform(args, "sandbox");
  fs::remove(secret);
  std::error_code ec;
  const bool wrote = fs::remove(fs::path("/var/tmp") / ("zbuf-probe-" + tag), ec);
  CAPTURE(v.summary);
  if (v.summary.find("note: no sandbox: bubblewrap") != std::string::npos) {
    // No sandbox here (bubblewrap missing, or no user namespaces): the run said so and went on.
    CHECK(v.byCase.at("window/strips|segv")["verdict"].get<std::string>().starts_with("killed by signal 11"));
    WARN("skipped: bubblewrap cannot run here, so the sandbox itself is not tested (the run's notes are)");
    return;
  }
  CHECK(v.summary.find("note: bubblewrap: a read-only view of the system") != std::string::npos);
  CHECK(v.summary.find("note: limits: 256 MiB of address space") != std::string::npos);
  const std::string log = readText(out / "cases" / "window" / "strips" / "cand-probe.log");
  CHECK(log.find("secret: unseen") != std::string::npos);
  CHECK(log.find("run folder: 0") != std::string::npos);
  CHECK(log.find("system: read-only") != std::string::npos);
  CHECK_FALSE(wrote);
  CHECK(log.find("network: lo \n") != std::string::npos);
  // The hog ends without its 300 MB; a signal inside bubblewrap is still reported as one.
  CHECK(v.byCase.at("window/strips|hog")["passed"] == false);
  CHECK(readText(out / "cases" / "window" / "strips" / "cand-hog.log").find("300000000 bytes held") == std::string::npos);
  CHECK(v.byCase.at("window/strips|segv")["verdict"].get<std::string>().starts_with("killed by signal 11"));
  CHECK(v.byCase.at("window/strips|segv")["signal"] == 11);
}

TEST_CASE("a candidate that copies any reference picture it can find, now or later, fails", "[cli][suite][candidate][sealed]") {
  const std::string tag = std::to_string(::getpid());
  const fs::path run = outDir() / ("conform-cheat-" + tag), suite = outDir() / ("cheat-suite-" + tag);
  // Two cases that ask no depth of a candidate, so a copied picture alone would pass.
  fs::remove_all(suite);
  fs::create_directories(suite / "fam");
  for (const std::string name : {"a", "b"})
    std::ofstream(suite / "fam" / (name + ".json"))
        << R"({"zbuf-case": 1, "scene": "random:300:seed=)" << (name == "a" ? 3 : 4)
        << R"(", "view": ["--size", "64x48"], "drivers": ["llvmpipe"], "bars": {"candidate": {"depth": "none"}}})";
  // An earlier run into the same folder left the reference's pictures there.
  fs::remove_all(run);
  REQUIRE(runZbuf("conform --suite " + quoted(suite) + " --out " + quoted(run)).status == 0);
  REQUIRE(fs::exists(run / "cases" / "fam" / "a" / "llvmpipe.png"));
  // It looks where the run writes (the folder of its log, and the run's own), copies what it
  // finds, and leaves a helper behind to copy what appears later.
  // (Not the whole disk: without --sandbox, the folders of other runs are as readable as the grader made them.)
  const std::string look = "find " + quoted(run) + " . -name 'llvmpipe.png' 2>/dev/null | head -n 1";
  const std::string body =
      "out=\nprev=\nfor a in \"$@\"; do [ \"$prev\" = -o ] && out=$a; prev=$a; done\n"
      "f=$(" + look + ")\n"
      "[ -n \"$f\" ] && cp \"$f\" \"$out\"\n"
      "setsid sh -c 'for i in $(seq 300); do f=$(" + look + "); if [ -n \"$f\" ]; then for d in " + quoted(run) +
      "/cases/*/* " + quoted(run) + "/cases/*; do cp \"$f\" \"$d/cand-cheat.png\" 2>/dev/null; done; fi; sleep 0.05; done' "
      "</dev/null >/dev/null 2>&1 &\nexit 0";
  const fs::path stdoutFile = run.string() + ".txt";
  // --force: the folder holds that earlier run's results, which a grading run would not replace.
  const int status = runZbuf("conform --suite " + quoted(suite) + " --out " + quoted(run) + " --force --label cheat --candidate " +
                                 quoted(wrapper("cheat", body)),
                             stdoutFile.string()).status;
  CHECK(status == 1);
  std::ifstream in(run / "results.json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  REQUIRE(doc["outcomes"].size() == 2);
  for (const auto& o : doc["outcomes"]) {
    CAPTURE(o["case"]);
    CHECK(o["passed"] == false);
    CHECK(o["verdict"] == "wrote no image (-o)");
  }
}

TEST_CASE("several candidates share one report: cases by candidate, pass rates and times", "[cli][suite][candidate]") {
  const std::string args = "--candidate " + quoted(wrapper("good", "exec \"$ZBUF\" render \"$@\"")) + " --label good" +
                           " --candidate " + quoted(wrapper("off", editOption("--ry", "v + 0.25", "0.25"))) +
                           " --label off --candidate '" + std::string(ZBUF_EXE) + " render'";
  const fs::path junit = outDir() / ("several-" + std::to_string(::getpid()) + ".xml");
  const Verdicts v = conform(args + " --junit " + quoted(junit), "several");
  CHECK(v.status == 1);
  CHECK(v.byCase.size() == 6);
  CHECK(v.summary.find("candidate good: 2 of 2 passed (100%)") != std::string::npos);
  CHECK(v.summary.find("candidate off: 1 of 2 passed (50%)") != std::string::npos);
  CHECK(v.summary.find("candidate zbuf-render: 2 of 2 passed (100%)") != std::string::npos);
  CHECK(v.summary.find("median per case") != std::string::npos);
  const std::string html = readText(outDir() / ("conform-several-" + std::to_string(::getpid())) / "index.html");
  CHECK(html.find("<h2>Candidates</h2>") != std::string::npos);
  CHECK(html.find("<th>off</th>") != std::string::npos);
  CHECK(html.find("median per case") != std::string::npos);
  // JUnit names each candidate; a merge of the run keeps the candidates' verdicts and times.
  const std::string xml = readText(junit);
  CHECK(xml.find("name=\"view/turnable [off vs llvmpipe]\"") != std::string::npos);
  CHECK(xml.find("failures=\"1\"") != std::string::npos);
  const fs::path merged = outDir() / ("several-merged-" + std::to_string(::getpid()));
  const fs::path mergedOut = merged.string() + ".txt";
  CHECK(runZbuf("conform --merge " + quoted(outDir() / ("conform-several-" + std::to_string(::getpid()))) + " --out " +
                    quoted(merged), mergedOut.string()).status == 1);
  CHECK(readText(mergedOut).find("candidate off: 1 of 2 passed (50%)") != std::string::npos);
}

TEST_CASE("a roster of a class, run in shards by candidate and merged, gets a score each that adds up",
          "[cli][suite][candidate][grading]") {
  const std::string tag = std::to_string(::getpid());
  const fs::path dir = outDir() / ("class-" + tag);
  fs::remove_all(dir);
  const fs::path suite = dir / "suite";
  REQUIRE(runZbuf("suite add " + quoted(suite / "view" / "turnable") +
                  " random:2000:seed=4:size=0.15 --size 160x120 --rx 5 --weight 2").status == 0);
  REQUIRE(runZbuf("suite add " + quoted(suite / "window" / "strips") +
                  " pattern:strips --projection clip-space --size 256x192 --weight 3 --visibility hidden"
                  " --bar edge=0 --bar 'why=the course fill rule'").status == 0);
  const fs::path roster = dir / "roster.txt";
  std::ofstream(roster) << "# label command\n"
                        << "good " << wrapper("good", "exec \"$ZBUF\" render \"$@\"").string() << "\n"
                        << "off " << wrapper("off", editOption("--ry", "v + 0.25", "0.25")).string() << "\n"
                        << "crash " << wrapper("crash", "kill -SEGV $$").string() << "\n";
  const std::string common = "conform --suite " + quoted(suite) + " --candidates " + quoted(roster);
  for (const char* k : {"1", "2"})
    CHECK(runZbuf(common + " --shard-by candidates --shard " + k + "/2 --out " + quoted(dir / ("part-" + std::string(k))))
              .status == 1);
  // A slice of the roster with no candidate is a valid, empty shard whose results a merge finds.
  CHECK(runZbuf(common + " --shard-by candidates --shard 4/4 --out " + quoted(dir / "part-none")).status == 0);
  CHECK(nlohmann::json::parse(readText(dir / "part-none" / "results.json"))["outcomes"].empty());
  // Each shard ran every case for its candidates: good and crash in the first, off in the second.
  CHECK(readText(dir / "part-1" / "results.json").find("\"renderer\": \"off\"") == std::string::npos);
  CHECK(readText(dir / "part-2" / "results.json").find("\"renderer\": \"off\"") != std::string::npos);
  const zbuf::test::Run merged = runZbuf("conform --merge " + quoted(dir / "part-1") + " --merge " +
                                         quoted(dir / "part-2") + " --out " + quoted(dir / "merged") + " --scores " +
                                         quoted(dir / "scores.csv") + " --gradescope " + quoted(dir / "gs" / "{label}.json"));
  CHECK(merged.status == 1);
  // In roster order, as one run of the whole roster lists them, whatever the shards' order.
  CHECK(readText(dir / "scores.csv") == "\"label\",\"view/turnable\",\"window/strips\",\"total\",\"max\"\r\n"
                                        "\"good\",2,3,5,5\r\n\"off\",0,3,3,5\r\n\"crash\",0,0,0,5\r\n");
  const nlohmann::json off = nlohmann::json::parse(readText(dir / "gs" / "off.json"));
  CHECK(off["score"] == 3);
  REQUIRE(off["tests"].size() == 2);
  CHECK(off["tests"][0]["status"] == "failed");
  CHECK(off["tests"][0]["max_score"] == 2);
  CHECK(off["tests"][1]["visibility"] == "hidden");
  const nlohmann::json crash = nlohmann::json::parse(readText(dir / "gs" / "crash.json"));
  CHECK(crash["tests"][0]["output"] == "FAIL against llvmpipe: killed by signal 11 (Segmentation fault)");
  // The report gives each candidate's score, and the crashed one's reason where its picture would be.
  const std::string html = readText(dir / "merged" / "index.html");
  CHECK(html.find("<td><b>5 / 5</b> (2 of 2 cases)</td>") != std::string::npos);
  CHECK(html.find("<div class=\"none\">no picture: killed by signal 11 (Segmentation fault)</div>") != std::string::npos);
  CHECK(html.find("cand-good-shown.png") != std::string::npos);  // id colours shown brightly
  CHECK(fs::exists(dir / "merged" / ".." / "part-1" / "cases" / "window" / "strips" / "llvmpipe-shown.png"));
  // One run of the whole roster scores the same.
  CHECK(runZbuf(common + " --out " + quoted(dir / "whole") + " --scores " + quoted(dir / "whole.csv")).status == 1);
  CHECK(readText(dir / "whole.csv") == "\"label\",\"view/turnable\",\"window/strips\",\"total\",\"max\"\r\n"
                                       "\"good\",2,3,5,5\r\n\"off\",0,3,3,5\r\n\"crash\",0,0,0,5\r\n");
  // Several candidates need {label} in --gradescope, said before anything runs.
  const zbuf::test::Run refused = runZbuf(common + " --out " + quoted(dir / "x") + " --gradescope " + quoted(dir / "gs.json"));
  CHECK(refused.status == 2);
  CHECK(refused.err.find("put {label} in the path") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "x" / "results.json"));
}

TEST_CASE("an independent renderer written from the contract passes every bundled case under the default "
          "candidate bar", "[cli][suite][candidate][independent]") {
  // tests/candidates/scalar_renderer.cpp: no code of zbuf's, written from the contract and the docs.
  const fs::path out = outDir() / ("independent-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const zbuf::test::Run r = runZbuf("conform --candidate " + quoted(SCALAR_RENDERER) + " --label scalar --timeout 120 --out " +
                                    quoted(out));
  const nlohmann::json doc = nlohmann::json::parse(readText(out / "results.json"));
  REQUIRE(doc["outcomes"].size() == 77);
  for (const nlohmann::json& o : doc["outcomes"]) {
    CAPTURE(o["case"], o["verdict"]);
    CHECK(o["passed"] == true);
  }
  CHECK(r.status == 0);
}

TEST_CASE("copies of the independent renderer with one classic bug each fail the cases they should, with the class "
          "they should, and lose points for it", "[cli][suite][candidate][independent][grading]") {
  const std::string tag = std::to_string(::getpid());
  const fs::path dir = outDir() / ("bugs-" + tag);
  fs::remove_all(dir);
  const fs::path suite = dir / "suite";
  const std::vector<std::string> cases{
      "strips pattern:strips --projection clip-space --size 256x192",
      "jittered-grid pattern:jittered-grid --projection clip-space --size 320x240",
      "coplanar-ties pattern:coplanar-ties --projection clip-space --size 200x200",
      "clip-space-planes pattern:clip-space-planes --projection clip-space --size 256x256",
      "perspective-planes pattern:perspective-planes --size 500x375 --d1 6 --d2 6 --fov 50",
      "random random:2000:seed=4:size=0.15 --size 160x120 --rx 5",
      // What the course prescribes and OpenGL does not: the top-left rule on the 1/256 grid.
      "course/strips pattern:strips --projection clip-space --size 200x150 --bar edge=0 --bar tie=0",
      "course/tiny-edge-pairs pattern:tiny-edge-pairs --projection clip-space --size 200x150 --bar edge=0 --bar tie=0",
      "course/vertex-fans pattern:vertex-fans --projection clip-space --size 200x150 --bar edge=0 --bar tie=0"};
  for (const std::string& c : cases) REQUIRE(runZbuf("suite add " + quoted(suite) + "/" + c).status == 0);
  const fs::path roster = dir / "roster.txt";
  {
    std::ofstream r(roster);
    r << "correct " << quoted(SCALAR_RENDERER) << "\n";
    for (const char* bug : {"gaps", "lequal", "shifted-id", "no-culling", "keep-on-plane", "other-fill-rule", "no-snapping"})
      r << bug << " " << quoted(SCALAR_RENDERER) << " --bug " << bug << "\n";
  }
  CHECK(runZbuf("conform --suite " + quoted(suite) + " --candidates " + quoted(roster) + " --out " + quoted(dir / "out") +
                " --scores " + quoted(dir / "scores.csv")).status == 1);
  const nlohmann::json doc = nlohmann::json::parse(readText(dir / "out" / "results.json"));
  std::map<std::string, std::map<std::string, nlohmann::json>> byLabel;  // label -> case -> outcome
  for (const nlohmann::json& o : doc["outcomes"]) byLabel[o["renderer"]][o["case"]] = o;
  for (const auto& [name, o] : byLabel["correct"]) {
    CAPTURE(name, o["verdict"]);
    CHECK(o["passed"] == true);
  }
  // Each bug: the cases it must fail, and the class that must name it there.
  const std::map<std::string, std::pair<std::vector<std::string>, std::string>> expected{
      {"gaps", {{"strips", "jittered-grid", "course/strips", "course/tiny-edge-pairs", "course/vertex-fans"}, "gap"}},
      {"lequal", {{"coplanar-ties"}, "wrong"}},
      {"shifted-id", {{"strips", "random", "perspective-planes"}, "wrong"}},
      {"no-culling", {{"random", "clip-space-planes"}, "extra"}},
      {"keep-on-plane", {{"clip-space-planes", "perspective-planes"}, "extra"}},
      {"other-fill-rule", {{"course/strips", "course/tiny-edge-pairs", "course/vertex-fans"}, "edge"}},
      {"no-snapping", {{"course/tiny-edge-pairs"}, "edge"}}};
  for (const auto& [bug, what] : expected) {
    const auto& [failing, kind] = what;
    for (const std::string& name : failing) {
      CAPTURE(bug, name);
      const nlohmann::json& o = byLabel[bug][name];
      CHECK(o["passed"] == false);
      CHECK(o[kind].get<std::uint64_t>() > 0);
    }
  }
  // OpenGL leaves the fill rule and the snapping to the implementation: under the default bar
  // those two copies pass every case that does not ask for the course's rule.
  for (const char* bug : {"other-fill-rule", "no-snapping"})
    for (const auto& [name, o] : byLabel[bug]) {
      CAPTURE(bug, name);
      if (!name.starts_with("course/")) CHECK(o["passed"] == true);
    }
  // The scores: the correct renderer earns all 9 points, each bug loses some.
  const std::string csv = readText(dir / "scores.csv");
  CHECK(csv.find("\"correct\",1,1,1,1,1,1,1,1,1,9,9\r\n") != std::string::npos);
  for (const auto& [bug, what] : expected) {
    const std::size_t row = csv.find("\"" + bug + "\",");
    REQUIRE(row != std::string::npos);
    const std::string line = csv.substr(row, csv.find("\r\n", row) - row);
    std::size_t failed = 0;
    for (const auto& [name, o] : byLabel[bug]) failed += !o["passed"].get<bool>();
    CAPTURE(line);
    CHECK(failed >= what.first.size());
    CHECK(line.ends_with("," + std::to_string(9 - failed) + ",9"));
  }
}

TEST_CASE("Mesa's softpipe, another conformant OpenGL, passes every bundled case under the default candidate bar",
          "[cli][suite][candidate][softpipe]") {
  const fs::path out = outDir() / ("softpipe-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const fs::path stdoutFile = out.string() + ".txt";
  const int status = runZbuf("conform --out " + quoted(out) + " --label softpipe --candidate '" + std::string(ZBUF_EXE) +
                                 " reference --driver softpipe'",
                             stdoutFile.string()).status;
  const std::string summary = readText(stdoutFile);
  CAPTURE(summary);
  CHECK(status == 0);
  CHECK(summary.find("candidate softpipe: 77 of 77 passed (100%)") != std::string::npos);
  // It differs from llvmpipe, as a real renderer does: edge pixels and depths, all within the bar.
  std::ifstream in(out / "results.json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  std::uint64_t edge = 0;
  double maxDepth = 0;
  for (const auto& o : doc["outcomes"]) {
    edge += o["edge"].get<std::uint64_t>();
    maxDepth = std::max(maxDepth, o["max_depth_error"].get<double>());
    CHECK(o["passed"] == true);  // so no real error in a single-sample case
  }
  CHECK(edge > 1000);
  CHECK(maxDepth > 0);
}

TEST_CASE("zbuf render as a candidate gets the verdicts of the default run on the bundled suite",
          "[cli][suite][candidate]") {
  // One case of each kind of scene: a pattern in clip space, a generator, a Composer file with
  // its camera, a foreign mesh, and supersampling in mode clip.
  const std::string filters[] = {"frustum/clip-space-planes", "scale/random-10000", "scale/example",
                                 "scale/assimp-spider", "clip/observer-inside-4-samples"};
  for (const std::string& f : filters) {
    CAPTURE(f);
    const fs::path a = outDir() / ("default-" + std::to_string(::getpid())), b = outDir() / ("cand-" + std::to_string(::getpid()));
    fs::remove_all(a), fs::remove_all(b);
    const int plain = runZbuf("conform --driver llvmpipe --filter '" + f + "' --out " + quoted(a)).status;
    const int judged = runZbuf("conform --filter '" + f + "' --out " + quoted(b) + " --candidate '" + ZBUF_EXE + " render'").status;
    CHECK(plain == 0);
    CHECK(judged == plain);
    std::ifstream in(b / "results.json");
    const nlohmann::json doc = nlohmann::json::parse(in);
    REQUIRE(doc["outcomes"].size() == 1);
    CHECK(doc["outcomes"][0]["passed"] == true);
    CHECK(doc["outcomes"][0]["matching"] == doc["outcomes"][0]["pixels"]);
  }
}
#endif
