// zbuf-view: the interactive renderer. `zbuf-view [SCENE] [--cam FILE] [zbuf render's view
// options] [--compare] [--screenshot FILE]`; with no scene it opens the bundled example
// with its camera. --screenshot renders, grabs the whole window into FILE and exits (the
// README's pictures, and a script's check of the window offscreen).
#include <cstdio>
#include <filesystem>

#include <malloc.h>

#include <QApplication>
#include <QLabel>
#include <QTimer>

#include <CLI/CLI.hpp>

#include "harness/conformance_patterns.h"
#include "renderer/io/data_dir.h"
#include "renderer/session/render_options_cli11.h"
#include "viewer/main_window.h"

namespace {

struct ViewerArgs {
  zbuf::RenderOptions view;
  std::string screenshot;
  std::string saveImage;  // with --screenshot: the canvas's picture too, as Save image writes it
  bool compare = false, autoRedraw = false, progressive = false;
  std::string driver = "llvmpipe";
  int threads = 0;
  double timeout = 600;
  std::string pixel;  // "X,Y": shown as if clicked, for screenshots
  std::string select, tool;  // the hierarchy node selected at start (name or index), and the tool
  std::string editViews;     // "A,B": the two edit views shown at start (front, side, top)
  int redraws = 1;    // with --screenshot: presses of Redraw before it
};

}  // namespace

int main(int argc, char** argv) {
  // Each frame's planes (the picture, its depth, the depth view, the triangle ids) are made on
  // the render thread and freed a frame later. By glibc's defaults that memory went back to
  // the kernel as it was freed, and every frame faulted it in anew, zeroed page by page on the
  // render thread's core, and the next Redraw at one sample found its caches full of those
  // pages (docs/viewer.md). Kept in the process, a frame reuses the last one's memory; planes
  // over 32 MB (glibc's largest threshold) are still mapped apiece. One arena: the render
  // thread's own arena grows by heaps of 64 MB, and a heap that a freed frame left empty is
  // unmapped whatever the thresholds say, so at 1280x720 every other frame faulted its 16 MB
  // in again (9 ms). No hot loop allocates, so the threads sharing one arena's lock costs nothing.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  mallopt(M_ARENA_MAX, 1);
  zbuf::registerConformancePatterns();  // "pattern:NAME" scenes, as zbuf render draws them
  CLI::App app{"zbuf-view: the interactive Z-buffer renderer, with OpenGL beside it"};
  ViewerArgs a;
  zbuf::addRenderOptions(app, a.view, false);
  app.add_option("--screenshot", a.screenshot, "Render, save the whole window into FILE (PNG) and exit");
  app.add_option("--save-image", a.saveImage,
                 "With --screenshot: also write the colour canvas to FILE, as Save image does (what zbuf render's -o "
                 "writes for the window's command line)");
  app.add_flag("--compare", a.compare, "Turn on \"Compare with OpenGL\"");
  app.add_option("--driver", a.driver, "OSMesa driver for the comparison: llvmpipe or softpipe (once per process)")
      ->check(CLI::IsMember(zbuf::kReferenceDriverNames.names()))
      ->capture_default_str();
  app.add_flag("--auto-redraw", a.autoRedraw, "Redraw on every slider move");
  app.add_flag("--progressive", a.progressive, "Show each supersampling pass");
  app.add_option("--threads", a.threads, "Render threads (0, the default: one per core, but a single pass under 2,000 triangles and 1 Mpx is drawn by one)")->capture_default_str();
  app.add_option("--select", a.select, "Select this hierarchy node (its name or index) after loading");
  app.add_option("--tool", a.tool, "The tool: select, move, rotate, trackball, vertex or paint")
      ->check(CLI::IsMember(zbuf::viewer::kToolNames.names()));
  app.add_option("--edit-views", a.editViews, "A,B: show two orthographic edit views (front, side or top), e.g. front,side")
      ->check([](const std::string& text) -> std::string {
        const auto comma = text.find(',');
        if (comma == std::string::npos || !zbuf::parseEditView(text.substr(0, comma)) ||
            !zbuf::parseEditView(text.substr(comma + 1)))
          return "expected two of front, side and top, as A,B (found '" + text + "')";
        return {};
      });
  app.add_option("--pixel", a.pixel, "X,Y: show pixel (X, Y) of the colour canvas (column, row from the top) as if clicked");
  app.add_option("--redraws", a.redraws, "With --screenshot: press Redraw N times first (the median shows)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--timeout", a.timeout, "With --screenshot: give up after this many seconds")->capture_default_str();
  try {
    app.parse(argc, argv);
    // The rules between options, and what moves (a keyframe file read now): mistakes before a window.
    a.view.check();
    (void)a.view.animation();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "zbuf-view: %s (see zbuf-view --help)\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "zbuf-view: %s\n", e.what());
    return 2;
  }

  QApplication qapp(argc, argv);
  QApplication::setOrganizationName("zbuf");
  QApplication::setApplicationName("zbuf-view");

  // Without a scene, the bundled example with its camera.
  std::string scene = a.view.scene, camera = a.view.camFile;
  if (scene.empty()) {
    try {
      const std::filesystem::path examples = std::filesystem::path(zbuf::dataDirectory()) / "examples";
      scene = (examples / "table.sc").string();
      if (camera.empty()) camera = (examples / "table.cam").string();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "zbuf-view: %s\n", e.what());
      return 2;
    }
  }

  zbuf::viewer::ViewerOptions options;
  options.loadSettings = a.view.loadSettings();
  options.threads = a.threads;
  options.compare = a.compare;
  options.driver = a.driver;
  options.autoRedraw = a.autoRedraw;
  options.progressive = a.progressive;
  zbuf::viewer::MainWindow window(options);
  window.setCompare(a.compare);

  // The view options apply once, after the first load, as `zbuf render` applies them.
  bool first = true;
  int exitCode = 0;
  QObject::connect(&window, &zbuf::viewer::MainWindow::loadFinished, &window, [&](bool ok) {
    if (!first) return;
    first = false;
    if (!ok) {
      std::fprintf(stderr, "zbuf-view: %s\n", window.errorText().toStdString().c_str());
      if (!a.screenshot.empty()) {
        exitCode = 2;
        qapp.quit();
      }
      return;
    }
    if (!window.applyOptions(a.view)) {
      std::fprintf(stderr, "zbuf-view: %s\n", window.errorText().toStdString().c_str());
      if (!a.screenshot.empty()) {
        exitCode = 2;
        qapp.quit();
        return;
      }
    }
    // A scene with no camera opens fitted into the view, unless the command line gave the view.
    if (!a.view.givesSliders() && !window.state().camera() &&
        window.state().view().projection.kind != zbuf::Projection::ClipSpace)
      window.fitView();
    if (const auto tool = zbuf::viewer::kToolNames.parse(a.tool)) window.hierarchyPanel()->setTool(*tool);
    if (!a.select.empty()) {
      const auto& nodes = window.hierarchy().graph().nodes;
      int found = -1;
      for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].name == a.select || std::to_string(i) == a.select) found = int(i);
      if (found < 0) {
        std::fprintf(stderr, "zbuf-view: --select: no node named '%s' in the scene's hierarchy\n", a.select.c_str());
        if (!a.screenshot.empty()) {
          exitCode = 2;
          qapp.quit();
          return;
        }
      }
      window.selectNode(found);
    }
    if (!a.editViews.empty()) {
      const auto comma = a.editViews.find(',');
      window.setEditViews(true, *zbuf::parseEditView(a.editViews.substr(0, comma)),
                          *zbuf::parseEditView(a.editViews.substr(comma + 1)));
    }
    window.redraw();
  });
  if (!a.screenshot.empty()) {
    QObject::connect(&window, &zbuf::viewer::MainWindow::frameShown, &window, [&](bool final) {
      if (!final || first || !window.idle()) return;
      if (--a.redraws > 0) {
        window.redraw();
        return;
      }
      if (!a.pixel.empty()) {
        int x = 0, y = 0;
        if (std::sscanf(a.pixel.c_str(), "%d,%d", &x, &y) == 2) window.inspectPixel(x, y);
      }
      QTimer::singleShot(50, &window, [&] {
        if (!window.grab().save(QString::fromStdString(a.screenshot))) {
          std::fprintf(stderr, "zbuf-view: %s: cannot write the screenshot\n", a.screenshot.c_str());
          exitCode = 2;
        } else {
          std::printf("zbuf-view: wrote %s\n", a.screenshot.c_str());
          // What the window showed, for scripts: its command line, the time line and the counts.
          std::printf("%s\n", window.commandLine().toStdString().c_str());
          for (const char* name : {"time", "counts", "compareCounts", "pixelInfo"})
            if (auto* label = window.findChild<QLabel*>(name); label && !label->text().isEmpty())
              std::printf("%s\n", label->text().toStdString().c_str());
        }
        // After the grab and the labels: saving says so in the time line.
        if (!a.saveImage.empty() && !window.saveImage(QString::fromStdString(a.saveImage))) {
          std::fprintf(stderr, "zbuf-view: %s: %s\n", a.saveImage.c_str(), window.errorText().toStdString().c_str());
          exitCode = 2;
        }
        qapp.quit();
      });
    });
    QTimer::singleShot(int(a.timeout * 1000), &window, [&] {
      std::fprintf(stderr, "zbuf-view: no picture after %g s\n", a.timeout);
      exitCode = 3;
      qapp.quit();
    });
  }
  window.show();
  window.loadBoth(QString::fromStdString(scene), QString::fromStdString(camera));
  const int rc = qapp.exec();
  return exitCode ? exitCode : rc;
}
