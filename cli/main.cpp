// zbuf: the command-line front end. Every subcommand reports a user error as one line on
// stderr and exits with status 2; a failed check (a later `compare` or `conform`) exits 1.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/animate_command.h"
#include "cli/bench_command.h"
#include "cli/conformance_commands.h"
#include "renderer/io/data_dir.h"
#include "cli/render_command.h"
#include "cli/scene_commands.h"
#include "cli/suite_commands.h"
#include "cli/command_options.h"
#include "renderer/session/render_options_cli11.h"
#include "harness/conformance_patterns.h"
#include "renderer/io/image_io_module.h"
#include "renderer/io/module_loader.h"
#include "renderer/scene/assimp_sandbox.h"
#include "renderer/scene/printable.h"

int main(int argc, char** argv) {
  zbuf::registerConformancePatterns();  // "pattern:NAME" scenes, for render, info and the suites
  CLI::App app{"zbuf: a software Z-buffer renderer checked pixel by pixel against OpenGL"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    std::string data;
    try {
      data = zbuf::dataDirectory();
    } catch (const std::exception& e) {
      data = e.what();
    }
#ifdef ZBUF_LINK_MODULES
    const std::string modules = "linked in";
#else
    const std::string modules = zbuf::moduleDirectory(zbuf::kImageIoModuleFile);
#endif
    std::string importer = zbuf::importHelperPath();
    if (importer.empty()) importer = "not found, foreign files import in a forked child";
    return std::string("zbuf ") + ZBUF_VERSION + " (data: " + data + "; modules: " +
           (modules.empty() ? std::string("not found") : modules) + "; importer: " + importer + ")";
  });
  int exitCode = 0;
  zbuf::cli::addRenderCommand(app, exitCode);
  zbuf::cli::addAnimateCommand(app, exitCode);
  zbuf::cli::addInfoCommand(app, exitCode);
  zbuf::cli::addConvertCommand(app, exitCode);
  zbuf::cli::addGenerateCommand(app, exitCode);
  zbuf::cli::addTreeCommand(app, exitCode);
#ifdef ZBUF_HAVE_REFERENCE
  zbuf::cli::addReferenceCommand(app, exitCode);
  zbuf::cli::addConformCommand(app, exitCode);
  zbuf::cli::addHistoryCommand(app, exitCode);
#endif
  zbuf::cli::addCompareCommand(app, exitCode);
  zbuf::cli::addGoldenCommand(app, exitCode);
  zbuf::cli::addSuiteCommand(app, exitCode);
  zbuf::cli::addBenchCommand(app, exitCode);
  std::string names;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (!sub->get_group().empty()) names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::fprintf(stderr, "zbuf: unknown command '%s' (commands: %s)\n", argv[1], names.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "zbuf: %s (see zbuf --help)\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Messages quote file contents and names: printable() keeps control bytes off the terminal.
    std::fprintf(stderr, "zbuf: %s\n", zbuf::printable(e.what()).c_str());
    return 2;
  }
  return exitCode;
}
