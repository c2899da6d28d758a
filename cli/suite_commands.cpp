// `zbuf suite add` and `zbuf suite check`. See suite_commands.h; the format is docs/suites.md.
#include "cli/suite_commands.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "cli/command_options.h"
#include "renderer/session/render_options_cli11.h"
#include "harness/suite.h"

namespace fs = std::filesystem;

namespace zbuf::cli {
namespace {

struct AddOptions {
  std::string target, note;
  std::vector<std::string> tags, drivers, bar;
  double weight = 1;
  std::string visibility;
  bool force = false;
  RenderOptions view;
};

// The view options given on the command line, in the order CLI11 keeps them, as arguments.
std::vector<std::string> givenViewArguments(const CLI::App& cmd) {
  static const std::set<std::string> notView{"--cam",    "--note",       "--tag",  "--driver",
                                             "--force",  "--bar",        "--weight", "--visibility", "--help"};
  std::vector<std::string> out;
  for (const CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name();
    if (!opt->nonpositional() || notView.count(name) || opt->count() == 0) continue;
    if (name == "--depth-format")
      throw UsageError("--depth-format: a case compares every format its suite names (\"depth_formats\"), so it "
                       "takes none");
    for (const std::string& value : opt->results()) out.insert(out.end(), {name, value});
  }
  return out;
}

int add(const AddOptions& o, const CLI::App& cmd) {
  const std::vector<std::string> viewArgs = givenViewArguments(cmd);
  for (const std::string& d : o.drivers)
    if (!kReferenceDriverNames.parse(d)) throw UsageError(kReferenceDriverNames.expected("--driver", d));
  (void)makeViewingState(o.view);  // loads the scene and camera and checks the view: mistakes now, not at the run
  NewCase c;
  c.scene = o.view.scene;
  c.camera = o.view.camFile;
  c.note = o.note;
  c.view = viewArgs;
  c.drivers = o.drivers;
  c.tags = o.tags;
  c.bar = o.bar;
  if (cmd.get_option("--weight")->count()) c.weight = o.weight;
  c.visibility = o.visibility;
  const fs::path target(o.target);
  if (c.tags.empty() && target.has_parent_path()) c.tags.push_back(target.parent_path().filename().string());
  writeCaseFile(o.target, c, o.force);
  std::string file = o.target;
  if (fs::path(file).extension() != ".json") file += ".json";
  std::printf("wrote %s\n", file.c_str());
  return 0;
}

int check(const std::vector<std::string>& paths) {
  std::size_t mistakes = 0;
  for (const std::string& path : paths) {
    const std::vector<std::string> errors = checkSuite(path);
    for (const std::string& e : errors) std::fprintf(stderr, "%s\n", e.c_str());
    mistakes += errors.size();
    if (errors.empty()) {
      const Suite s = loadSuite(path);
      std::printf("%s: %zu case%s, all good\n", path.c_str(), s.cases.size(), s.cases.size() == 1 ? "" : "s");
    }
  }
  if (mistakes) std::fprintf(stderr, "%zu mistake%s\n", mistakes, mistakes == 1 ? "" : "s");
  return mistakes ? 2 : 0;
}

}  // namespace

void addSuiteCommand(CLI::App& app, int& exitCode) {
  CLI::App* suite = app.add_subcommand("suite", "Write and check conformance suites (folders of case files)");
  suite->require_subcommand(1);

  auto o = std::make_shared<AddOptions>();
  CLI::App* addCmd = suite->add_subcommand("add", "Write a case: PATH/NAME.json with a scene, a camera and a view "
                                                  "(zbuf render's options), run by zbuf conform --suite PATH");
  addCmd->add_option("CASE", o->target, "The case file to write: SUITE/[FAMILY/]NAME (.json is added)")->required();
  addRenderOptions(*addCmd, o->view);
  addCmd->add_option("--note", o->note, "What the case tests (shown in the report)");
  addCmd->add_option("--tag", o->tags, "A tag (repeat the option); default: the case's folder");
  addCmd->add_option("--driver", o->drivers, "Compare only against this driver (llvmpipe or softpipe; repeat)");
  addCmd->add_option("--bar", o->bar,
                     "The candidate bar, KEY=VALUE (repeat): edge, tie, real, gap (pixels, or any), depth (z24 steps, "
                     "or any), depth_slope, edge_subpixels, why; keys left out keep the suite's candidate bar");
  addCmd->add_option("--weight", o->weight, "Points the case is worth when a candidate passes it (default 1)");
  addCmd->add_option("--visibility", o->visibility,
                     "Who sees the case's result on an autograder: visible (default), hidden, after_due_date, "
                     "after_published");
  addCmd->add_flag("--force", o->force, "Replace the case file if it exists");
  addCmd->callback([o, addCmd, &exitCode] { exitCode = add(*o, *addCmd); });

  auto paths = std::make_shared<std::vector<std::string>>();
  CLI::App* checkCmd = suite->add_subcommand("check", "Check suites: every file parses, every field and view option is "
                                                      "known, every scene and camera loads; exit 2 on a mistake");
  checkCmd->add_option("SUITE", *paths, "Suite folders or suite.json manifests")->required();
  checkCmd->callback([paths, &exitCode] { exitCode = check(*paths); });
}

}  // namespace zbuf::cli
