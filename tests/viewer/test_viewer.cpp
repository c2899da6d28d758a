// zbuf-view driven as a user drives it, under QT_QPA_PLATFORM=offscreen: loads through the
// calls the buttons make, slider moves by key presses on the tracks, clicks on Redraw and on
// the canvas, typed numbers, shortcuts, a dropped file. Each picture the window shows is
// checked against what `zbuf render` (and `zbuf reference`, `zbuf compare`) make for the
// command line the window copies.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include <QApplication>
#include <QTransform>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QTreeWidget>
#include <QClipboard>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QTabBar>
#include <QTabWidget>
#include <QWheelEvent>
#include <QDir>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QUrl>

#include <glm/geometric.hpp>

#include "renderer/io/image_io.h"
#include "renderer/scene/gltf_hierarchy.h"
#include "renderer/scene/load_scene.h"
#include "renderer/session/mesh_editing.h"
#include "renderer/session/render_options.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/triangle_colors.h"
#include "harness/suite.h"
#include "viewer/generator_dialog.h"
#include "viewer/main_window.h"

#ifdef ZBUF_HAVE_REFERENCE
#include "harness/compare.h"
#include "harness/conformance_run.h"
#include "reference/osmesa_reference.h"
#endif

using zbuf::viewer::MainWindow;
using zbuf::viewer::Canvas;
using zbuf::viewer::SliderRow;

namespace {

const QString kExamples = QString(ZBUF_SOURCE_DIR) + "/examples";
const QString kScene = kExamples + "/table.sc";
const QString kCamera = kExamples + "/table.cam";

// Runs the event loop until the window has nothing loading or rendering and shows the
// frame of its last request.
bool waitIdle(const MainWindow& w, int ms = 60000) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (w.idle()) return true;
    QThread::msleep(2);
  }
  return false;
}

SliderRow* slider(MainWindow& w, const char* name) { return w.findChild<SliderRow*>(QString("slider-") + name); }

// `zbuf ARGS...` through the shell, as a user pastes a copied command; returns the status.
int runShell(const QString& command) {
  const std::string c = command.toStdString() + " > /dev/null 2>&1";
  const int status = std::system(c.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

QString withExe(QString command) {
  // The window names the CLI "zbuf"; the test runs the one it was built with.
  Q_ASSERT(command.startsWith("zbuf "));
  return QString(ZBUF_EXE) + command.mid(4);
}

// Pixel-for-pixel equality of a canvas and RGB8 rows (top row first); reports the first
// difference.
// `tolerance`: the largest difference allowed in a channel.
bool sameImage(const QImage& image, int w, int h, const std::vector<std::uint8_t>& rgb, QString& why,
               int tolerance = 0) {
  if (image.width() != w || image.height() != h) {
    why = QString("size %1x%2 vs %3x%4").arg(image.width()).arg(image.height()).arg(w).arg(h);
    return false;
  }
  const QImage im = image.convertToFormat(QImage::Format_RGB888);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uchar* p = im.constScanLine(y) + 3 * x;
      const std::uint8_t* q = rgb.data() + 3 * (std::size_t(y) * w + x);
      if (std::abs(p[0] - q[0]) > tolerance || std::abs(p[1] - q[1]) > tolerance || std::abs(p[2] - q[2]) > tolerance) {
        why = QString("pixel (%1, %2) from the top: %3 %4 %5 vs %6 %7 %8")
                  .arg(x).arg(y).arg(p[0]).arg(p[1]).arg(p[2]).arg(q[0]).arg(q[1]).arg(q[2]);
        return false;
      }
    }
  return true;
}

// Types `text` into a slider's number field and presses Return, as a user does.
void typeInto(MainWindow& w, const char* name, const QString& text) {
  QLineEdit* field = slider(w, name)->field();
  field->setFocus();
  field->selectAll();
  QTest::keyClicks(field, text);
  QTest::keyClick(field, Qt::Key_Return);
}

// The canvas against what `command` (the window's copied command line unless given) draws
// in zbuf render, within `tolerance` per channel.
bool canvasMatchesItsCommandLine(MainWindow& w, QString& why, QString command = {}, int tolerance = 0) {
  if (command.isEmpty()) command = w.commandLine();
  QTemporaryDir dir;
  const QString png = dir.filePath("render.png");
  if (runShell(withExe(command) + " -o " + png) != 0) {
    why = "zbuf render failed: " + command;
    return false;
  }
  int pw = 0, ph = 0;
  const std::vector<std::uint8_t> rgb = zbuf::readRgb8(png.toStdString(), pw, ph);
  return sameImage(w.canvas("color")->image(), pw, ph, rgb, why, tolerance);
}

// The window as the older tests drive it: canvases at 1:1 (a click at (x, y) is pixel
// (x, y)) and a redraw only on Redraw; the tests of the zoom and of auto-redraw set their own.
zbuf::viewer::ViewerOptions options() {
  zbuf::viewer::ViewerOptions o;
  o.zoom = 1;
  o.redrawWhenCheap = false;
  return o;
}

// A left-button drag on a widget as the platform sends it (the offscreen platform does not
// deliver QTest::mouseMove): press, moves in `steps`, release.
void drag(QWidget* w, QPointF from, QPointF to, int steps = 8, Qt::KeyboardModifiers mods = Qt::NoModifier,
          Qt::MouseButton button = Qt::LeftButton) {
  auto send = [&](QEvent::Type type, QPointF at, Qt::MouseButton b, Qt::MouseButtons buttons) {
    QMouseEvent e(type, at, w->mapToGlobal(at), b, buttons, mods);
    QApplication::sendEvent(w, &e);
  };
  send(QEvent::MouseButtonPress, from, button, button);
  for (int i = 1; i <= steps; ++i) send(QEvent::MouseMove, from + (to - from) * (double(i) / steps), Qt::NoButton, button);
  send(QEvent::MouseButtonRelease, to, button, Qt::NoButton);
}

// One turn of the wheel on a widget: `notches` of 120 (positive: away from the user).
void wheel(QWidget* w, QPointF at, int notches, Qt::KeyboardModifiers mods = Qt::NoModifier) {
  QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton, mods, Qt::NoScrollPhase, false);
  QApplication::sendEvent(w, &e);
}

// Vertices of the scene outside the view volume the window's state gives.
std::size_t verticesOutside(const MainWindow& w) {
  const zbuf::ViewingState& s = const_cast<MainWindow&>(w).state();
  const zbuf::ViewMatrices m = zbuf::makeViewMatrices(s.view(), s.camera());
  std::size_t n = 0;
  for (const glm::vec3& p : s.scene()->soup.positions) {
    const glm::dvec4 c = m.clipFromEye * m.eyeFromWorld * glm::dvec4(glm::dvec3(p), 1);
    if (!(c.w > 0 && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w)) ++n;
  }
  return n;
}

// A widget's rectangle in its window's coordinates.
QRect inWindow(const QWidget* widget) { return QRect(widget->mapTo(widget->window(), QPoint(0, 0)), widget->size()); }

// A pixel of the shown frame whose triangle belongs to hierarchy node `node`.
std::optional<QPoint> pixelOfNode(const MainWindow& w, int node) {
  const zbuf::viewer::Frame& f = *w.frame();
  const auto& objectNode = f.request.scene->objectNode;
  for (int y = 0; y < f.result.height; ++y)
    for (int x = 0; x < f.result.width; ++x) {
      const std::uint32_t id = f.triangleIds()[std::size_t(y) * std::size_t(f.result.width) + std::size_t(x)];
      if (id == 0) continue;
      const auto o = f.request.scene->origins.find(id - 1);
      // Away from the edges of its part, so that the click is not ambiguous.
      // A flat scene's node is its object's index + 1 (node 0 is the root).
      const int n = !o ? -1 : objectNode.empty() ? int(o->object) + 1 : objectNode[o->object];
      if (n == node && x > 2 && y > 2) return QPoint(x, y);
    }
  return std::nullopt;
}

// scripts/doc-images sets ZBUF_DOC_IMAGES to a folder: the editing tests then also leave
// there the canvases as the user saw them (the pictures in docs/editing.md).
void keepForDocs(MainWindow& w, const QString& name) {
  const QString folder = qEnvironmentVariable("ZBUF_DOC_IMAGES");
  if (folder.isEmpty()) return;
  auto* splitter = w.findChild<QSplitter*>("splitter");
  QWidget* canvases = splitter ? splitter->widget(1) : &w;
  QVERIFY(canvases->grab().save(QDir(folder).filePath(name)));
}

}  // namespace

class TestViewer : public QObject {
  Q_OBJECT

 private slots:
  void init() { QSettings().clear(); }

  void theExampleLoadsAndEverySliderMovesAndRedrawMatchesZbufRender() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    QVERIFY2(w.errorText().isEmpty(), qPrintable(w.errorText()));
    QVERIFY(w.frame());
    const std::uint64_t before = w.frame()->serial;

    // Every slider, one page up on its track, as the keyboard moves it.
    for (const char* name : {"d1", "d2", "fov", "rx", "ry", "rz", "tx", "ty", "tz", "width", "height", "samples"}) {
      SliderRow* row = slider(w, name);
      QVERIFY2(row, name);
      const double old = row->value();
      row->slider()->setFocus();
      QTest::keyClick(row->slider(), Qt::Key_PageUp);
      QVERIFY2(row->value() != old, name);
      QVERIFY2(w.errorText().isEmpty(), qPrintable(QString(name) + ": " + w.errorText()));
    }
    QCOMPARE(w.frame()->serial, before);  // auto-redraw is off: nothing drawn yet
    QTest::mouseClick(w.findChild<QPushButton*>("redraw"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QVERIFY(w.frame()->serial > before);
    const zbuf::ViewParams& v = w.state().view();
    QCOMPARE(w.frame()->request.view.rx, v.rx);
    QVERIFY(w.state().samples() > 1);

    // The time and the counts are shown.
    // A new size and sample count are a new job: the median starts again with it.
    QVERIFY2(w.findChild<QLabel*>("time")->text().contains(" ms (median of the last 1:"),
             qPrintable(w.findChild<QLabel*>("time")->text()));
    QTest::mouseClick(w.findChild<QPushButton*>("redraw"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QVERIFY2(w.findChild<QLabel*>("time")->text().contains(" ms (median of the last 2:"),
             qPrintable(w.findChild<QLabel*>("time")->text()));
    QVERIFY(w.findChild<QLabel*>("counts")->text().contains(QString::number(w.frame()->result.counts.rasterized) + " rasterized"));

    // "Copy command line" gives the command; run it, and it makes the canvas's picture.
    QTest::mouseClick(w.findChild<QPushButton*>("copyCommand"), Qt::LeftButton);
    const QString command = QApplication::clipboard()->text();
    QCOMPARE(command, w.commandLine());
    QVERIFY(command.startsWith("zbuf render "));
    QTemporaryDir dir;
    const QString png = dir.filePath("render.png"), exr = dir.filePath("render.exr");
    QCOMPARE(runShell(withExe(command) + " -o " + png + " --depth " + exr), 0);
    int pw = 0, ph = 0;
    const std::vector<std::uint8_t> rgb = zbuf::readRgb8(png.toStdString(), pw, ph);
    QString why;
    QVERIFY2(sameImage(w.canvas("color")->image(), pw, ph, rgb, why), qPrintable(why));
    const zbuf::Image depth = zbuf::readImage(exr.toStdString());
    QCOMPARE(depth.pixels.size(), w.frame()->result.depth.size());
    QVERIFY(depth.pixels == w.frame()->result.depth);
  }

  void addToSuiteWritesTheViewAsACaseThatDrawsTheCanvasPicture() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    for (const char* name : {"ry", "samples"}) {
      slider(w, name)->slider()->setFocus();
      QTest::keyClick(slider(w, name)->slider(), Qt::Key_PageUp);
    }
    QTest::mouseClick(w.findChild<QPushButton*>("redraw"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QVERIFY(w.findChild<QPushButton*>("addToSuite"));  // beside "Copy command line", Ctrl+Shift+A
    QTemporaryDir dir;
    QVERIFY(w.addToSuite(dir.filePath("mine/turned.json")));
    QVERIFY2(w.errorText().isEmpty(), qPrintable(w.errorText()));
    QVERIFY(w.findChild<QLabel*>("time")->text().contains("zbuf conform --suite"));
    // The suite checks, and its case is the canvas's view: the same matrices and passes.
    QCOMPARE(runShell(QString("'%1' suite check '%2'").arg(ZBUF_EXE, dir.path())), 0);
    const zbuf::Suite suite = zbuf::loadSuite(dir.path().toStdString());
    QCOMPARE(suite.cases.size(), std::size_t(1));
    QCOMPARE(suite.cases[0].name, std::string("mine/turned"));
    const zbuf::ConformanceCase c = zbuf::makeCase(suite.cases[0]);
    const zbuf::RenderRequest& shown = w.frame()->request;
    QVERIFY(c.job.eyeFromWorld == shown.job.eyeFromWorld);
    QVERIFY(c.job.clipFromEye == shown.job.clipFromEye);
    QCOMPARE(c.samples, shown.samples);
    QVERIFY(c.samples > 1);
    QCOMPARE(c.soup.size(), shown.soup().size());
#ifdef ZBUF_HAVE_REFERENCE
    // And it passes against llvmpipe, as the view does.
    QCOMPARE(runShell(QString("'%1' conform --driver llvmpipe --suite '%2' --out '%3'")
                          .arg(ZBUF_EXE, dir.path(), dir.filePath("out"))), 0);
#endif
    // Without a scene there is nothing to add, and the window says so.
    MainWindow empty(options());
    QVERIFY(!empty.addToSuite(dir.filePath("none.json")));
    QVERIFY(empty.errorText().contains("load a scene first"));
    QVERIFY(!QFileInfo::exists(dir.filePath("none.json")));
  }

  void theProjectionControlsDrawWhatZbufRenderDrawsForTheirCommandLine() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    auto* projection = w.findChild<QComboBox*>("projection");
    auto* preset = w.findChild<QComboBox*>("projectionPreset");
    QTemporaryDir dir;
    auto check = [&](const char* expect) {
      QTest::mouseClick(w.findChild<QPushButton*>("redraw"), Qt::LeftButton);
      QVERIFY(waitIdle(w));
      const QString command = w.commandLine();
      QVERIFY2(command.contains(expect), qPrintable(command));
      const QString png = dir.filePath("p.png");
      QCOMPARE(runShell(withExe(command) + " -o " + png), 0);
      int pw = 0, ph = 0;
      const std::vector<std::uint8_t> rgb = zbuf::readRgb8(png.toStdString(), pw, ph);
      QString why;
      QVERIFY2(sameImage(w.canvas("color")->image(), pw, ph, rgb, why), qPrintable(why));
    };
    projection->setFocus();
    QTest::keyClick(projection, Qt::Key_Down);  // perspective -> orthographic
    QVERIFY(w.state().view().projection.kind == zbuf::Projection::Orthographic);
    check("--projection orthographic ");
    emit preset->activated(preset->findText("isometric"));  // the user picks the preset
    QVERIFY(w.state().view().projection.kind == zbuf::Projection::Axonometric);
    QVERIFY(slider(w, "alpha")->isEnabled() && !slider(w, "phi")->isEnabled());
    check("--projection axonometric --axonometric isometric ");
    emit preset->activated(preset->findText("cabinet"));
    auto* face = w.findChild<QComboBox*>("face");
    face->setFocus();
    QTest::keyClick(face, Qt::Key_Down);  // xy -> zy
    slider(w, "phi")->slider()->setFocus();
    QTest::keyClick(slider(w, "phi")->slider(), Qt::Key_PageUp);
    check("--projection oblique --oblique 0.5,");
    QVERIFY(w.commandLine().contains("--face zy"));
    // A parallel volume may reach behind the observer; back in perspective that is refused.
    QLineEdit* d2 = slider(w, "d2")->field();
    d2->setFocus();
    d2->selectAll();
    QTest::keyClicks(d2, QString::number(3 * w.state().view().d1));
    QTest::keyClick(d2, Qt::Key_Return);
    QVERIFY2(w.errorText().isEmpty(), qPrintable(w.errorText()));
    projection->setFocus();
    QTest::keyClick(projection, Qt::Key_Home);  // perspective
    QVERIFY2(w.errorText().contains("d2 must be less than 2*d1"), qPrintable(w.errorText()));
    QVERIFY(w.state().view().projection.kind == zbuf::Projection::Oblique);
    QCOMPARE(projection->currentText(), QString("oblique"));
  }

  void theClipSwitchClipsAsZbufRenderClips() {
    MainWindow w(options());
    w.show();
    w.loadScene("random:3000:seed=7:size=0.5");
    QVERIFY(waitIdle(w));
    zbuf::ViewParams v = w.state().view();
    v.d1 = 1.2, v.d2 = 2, v.fov = 70;  // the observer inside the scene
    w.applyView(v);
    QTest::mouseClick(w.findChild<QCheckBox*>("clip"), Qt::LeftButton);
    QVERIFY(w.state().frustumMode() == zbuf::FrustumMode::Clip);
    QTest::mouseClick(w.findChild<QPushButton*>("redraw"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    const zbuf::Counts& c = w.frame()->result.counts;
    QVERIFY(c.clipped > 100);
    QVERIFY(w.findChild<QLabel*>("counts")->text().contains(QString("%1 clipped into %2 pieces").arg(c.clipped).arg(c.pieces)));
    const QString command = w.commandLine();
    QVERIFY(command.contains("--frustum clip"));
    QTemporaryDir dir;
    QCOMPARE(runShell(withExe(command) + " -o " + dir.filePath("c.png")), 0);
    int pw = 0, ph = 0;
    const std::vector<std::uint8_t> rgb = zbuf::readRgb8(dir.filePath("c.png").toStdString(), pw, ph);
    QString why;
    QVERIFY2(sameImage(w.canvas("color")->image(), pw, ph, rgb, why), qPrintable(why));
  }

  void loadingACameraResetsTheSlidersToItsValues() {
    MainWindow w(options());
    w.show();
    w.loadScene(kScene);
    QVERIFY(waitIdle(w));
    slider(w, "rx")->slider()->setFocus();
    QTest::keyClick(slider(w, "rx")->slider(), Qt::Key_PageDown);
    QVERIFY(w.state().view().rx != 0);
    w.loadCamera(kCamera);
    QVERIFY(waitIdle(w));
    const zbuf::Camera cam = zbuf::loadCameraFile(kCamera.toStdString(), {});
    QCOMPARE(slider(w, "d1")->value(), double(cam.focalDistance));
    QCOMPARE(slider(w, "fov")->value(), double(cam.verticalFov) * 180.0 / 3.14159265358979323846);
    for (const char* r : {"rx", "ry", "rz", "tx", "ty", "tz"}) QCOMPARE(slider(w, r)->value(), 0.0);
    // d2 fitted to the scene (contract section 2), and the field shows the state's value.
    const zbuf::ViewParams fitted = zbuf::viewForCamera(cam, w.state().scene()->soup.bounds, w.state().view());
    QCOMPARE(w.state().view().d2, fitted.d2);
    QCOMPARE(slider(w, "d2")->value(), fitted.d2);
    QVERIFY(w.commandLine().contains("--cam " + kCamera));
  }

  void aBadSceneFileIsReportedWithItsPlaceAndTheOldSceneStays() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    const QImage picture = w.canvas("color")->image();
    const zbuf::ViewParams view = w.state().view();
    const QString bad = QString(ZBUF_SOURCE_DIR) + "/tests/data/composer/bad/norm-instead-of-pos.sc";
    QSignalSpy finished(&w, &MainWindow::loadFinished);
    w.loadScene(bad);
    QVERIFY(waitIdle(w));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY2(w.errorText().contains("norm-instead-of-pos.sc:") && w.errorText().contains("expected 'pos', found 'norm'"),
             qPrintable(w.errorText()));
    QCOMPARE(QString::fromStdString(w.state().scene()->source), kScene);
    QCOMPARE(w.state().view().d1, view.d1);
    QCOMPARE(w.state().view().d2, view.d2);
    QCOMPARE(w.canvas("color")->image(), picture);
    // A missing camera file too.
    w.loadCamera(kExamples + "/no-such.cam");
    QVERIFY(waitIdle(w));
    QVERIFY2(w.errorText().contains("no-such.cam"), qPrintable(w.errorText()));
    QCOMPARE(QString::fromStdString(w.state().cameraFile()), kCamera);
    // The next good action clears the message.
    w.loadScene(kScene);
    QVERIFY(waitIdle(w));
    QVERIFY(w.errorText().isEmpty());
  }

  void anImpossibleViewIsRefusedInWordsAndTheSlidersStay() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    const double d1 = w.state().view().d1, d2 = w.state().view().d2;
    QLineEdit* field = slider(w, "d2")->field();
    field->setFocus();
    field->selectAll();
    QTest::keyClicks(field, QString::number(3 * d1));
    QTest::keyClick(field, Qt::Key_Return);
    QVERIFY2(w.errorText().contains("d2 must be less than 2*d1"), qPrintable(w.errorText()));
    QCOMPARE(w.state().view().d2, d2);
    QCOMPARE(slider(w, "d2")->value(), d2);
    // Not a number at all.
    field->selectAll();
    QTest::keyClicks(field, "twelve");
    QTest::keyClick(field, Qt::Key_Return);
    QVERIFY2(w.errorText().contains("not a number"), qPrintable(w.errorText()));
    QCOMPARE(w.state().view().d2, d2);
    // A good number is taken exactly.
    field->selectAll();
    QTest::keyClicks(field, "2.5");
    QTest::keyClick(field, Qt::Key_Return);
    QCOMPARE(w.state().view().d2, 2.5);
    QVERIFY(w.errorText().isEmpty());
    QVERIFY(w.commandLine().contains("--d2 2.5 "));
  }

  void theBlurControlsAndTheTimelineDrawWhatZbufRenderDrawsForTheirCommandLine() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    typeInto(w, "samples", "8");
    typeInto(w, "aperture", "0.3");
    typeInto(w, "focus", "8.5");
    QCOMPARE(w.state().depthOfField().aperture, 0.3);
    QCOMPARE(w.state().depthOfField().focus, 8.5);
    QVERIFY(!slider(w, "shutter")->isEnabled());  // nothing moves yet
    QVERIFY(w.loadKeys(kExamples + "/table-animation.json"));
    QVERIFY(slider(w, "shutter")->isEnabled());
    QCOMPARE(w.state().frame(), 0.0);
    auto* timeline = w.findChild<QSlider*>("timeline");
    QCOMPARE(timeline->minimum(), 0);
    QCOMPARE(timeline->maximum(), 47);
    // Two steps forward and one back with the buttons, then a drag of the timeline.
    QTest::mouseClick(w.findChild<QPushButton*>("nextFrame"), Qt::LeftButton);
    QTest::mouseClick(w.findChild<QPushButton*>("nextFrame"), Qt::LeftButton);
    QTest::mouseClick(w.findChild<QPushButton*>("prevFrame"), Qt::LeftButton);
    QCOMPARE(w.state().frame(), 1.0);
    timeline->setFocus();
    for (int i = 0; i < 19; ++i) QTest::keyClick(timeline, Qt::Key_Right);
    QCOMPARE(w.state().frame(), 20.0);
    QCOMPARE(w.state().view().ry, zbuf::readKeyframeFile((kExamples + "/table-animation.json").toStdString())
                                      .viewAt(w.state().view(), 20)
                                      .ry);  // the keyed slider moved with the frame
    typeInto(w, "shutter", "0.5");
    QTest::mouseClick(w.findChild<QPushButton*>("redraw"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.frame()->request.frame, 20.0);
    QCOMPARE(int(w.frame()->request.passes.size()), 8);
    QVERIFY(w.findChild<QLabel*>("frame")->text().contains("frame 20 of 0..47"));
    QVERIFY(w.findChild<QLabel*>("frame")->text().contains(" ms to draw"));
    const QString command = w.commandLine();
    QVERIFY2(command.contains("--dof 0.3,8.5") && command.contains("--frame 20 --shutter 0.5"), qPrintable(command));
    QString why;
    QVERIFY2(canvasMatchesItsCommandLine(w, why), qPrintable(why));
    // Clearing the keys stops everything moving.
    QTest::mouseClick(w.findChild<QPushButton*>("clearKeys"), Qt::LeftButton);
    QVERIFY(!w.state().animation());
    QVERIFY(!w.commandLine().contains("--keys"));
  }

  void playingTheTimelineDrawsFrameAfterFrameAndPauseStopsIt() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    QVERIFY(w.loadKeys(kExamples + "/table-animation.json"));
    QVERIFY(waitIdle(w));
    std::vector<double> framesShown;
    connect(&w, &MainWindow::frameShown, this, [&](bool final) {
      if (final) framesShown.push_back(w.frame()->request.frame);
    });
    auto* play = w.findChild<QPushButton*>("play");
    QTest::mouseClick(play, Qt::LeftButton);
    QVERIFY(w.playing());
    QElapsedTimer t;
    t.start();
    while (framesShown.size() < 5 && t.elapsed() < 30000) QTest::qWait(10);
    QVERIFY2(framesShown.size() >= 5, "the player did not advance");
    for (std::size_t i = 1; i < framesShown.size(); ++i) QCOMPARE(framesShown[i], framesShown[i - 1] + 1);
    QVERIFY(w.findChild<QLabel*>("frame")->text().contains("playing"));
    QTest::mouseClick(play, Qt::LeftButton);  // pause
    QVERIFY(!w.playing());
    QVERIFY(waitIdle(w));
    const double stopped = w.state().frame();
    QTest::qWait(300);
    QCOMPARE(w.state().frame(), stopped);
    QCOMPARE(w.frame()->request.frame, stopped);
  }

  void badKeyframesAreReportedWithTheirPlaceAndTheAnimationStays() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    QVERIFY(w.loadKeys(kExamples + "/table-animation.json"));
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.json");
    std::ofstream(bad.toStdString()) << "{\"zbuf-keys\": 1,\n \"objects\": [{\"object\": \"teapot\", \"spin\": [{\"frame\": 0, \"value\": 1}]}]}";
    QVERIFY(!w.loadKeys(bad));
    QVERIFY2(w.errorText().contains(bad + ":2:25: object 'teapot' is not in the scene"), qPrintable(w.errorText()));
    QVERIFY(w.state().animation());  // the good keys are still there
    QVERIFY(w.commandLine().contains("table-animation.json"));
    // A scene without the keyed objects puts the keys aside, and says so.
    w.loadScene("random:100:seed=2");
    QVERIFY(waitIdle(w));
    QVERIFY(!w.state().animation());
    QVERIFY2(w.errorText().contains("do not fit this scene"), qPrintable(w.errorText()));
  }

  void clickingAPixelNamesItsTriangleObjectPolygonAndDepth() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    const zbuf::viewer::Frame& f = *w.frame();
    // A pixel of the floor's first object, near the canvas centre.
    int px = -1, py = -1;
    for (int y = f.result.height / 2; y < f.result.height && px < 0; ++y)
      for (int x = f.result.width / 2; x < f.result.width; ++x)
        if (f.result.depth[std::size_t(y) * f.result.width + x] < 1) {
          px = x, py = y;
          break;
        }
    QVERIFY(px >= 0);
    const std::size_t k = std::size_t(py) * f.result.width + px;
    const std::uint32_t colour = std::uint32_t(f.result.rgb[3 * k]) << 16 | std::uint32_t(f.result.rgb[3 * k + 1]) << 8 |
                                 f.result.rgb[3 * k + 2];
    const auto triangle = zbuf::triangleOfColor(zbuf::ColorMode::Random, colour);
    QVERIFY(triangle);
    const auto origin = f.request.scene->origins.find(*triangle);
    QVERIFY(origin);
    QTest::mouseClick(w.canvas("color"), Qt::LeftButton, {}, QPoint(px, py));
    const QString info = w.pixelInfo();
    QVERIFY2(info.contains(QString("Pixel (%1, %2)").arg(px).arg(f.result.height - 1 - py)), qPrintable(info));
    QVERIFY2(info.contains(QString("triangle %1, object %2").arg(*triangle).arg(origin->object)), qPrintable(info));
    if (origin->objectName) QVERIFY(info.contains("'" + QString::fromStdString(*origin->objectName) + "'"));
    QVERIFY2(info.contains(QString("z24 %1").arg(f.result.depthZ24[k])), qPrintable(info));
    // Hovering the background says so.
    // (QTest::mouseMove is not delivered by the offscreen platform: the event is sent as
    // the platform would send it.)
    QMouseEvent move(QEvent::MouseMove, QPointF(0, 0), w.canvas("color")->mapToGlobal(QPointF(0, 0)), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(w.canvas("color"), &move);
    QVERIFY2(w.pixelInfo().contains("background"), qPrintable(w.pixelInfo()));
  }

  void aClickSelectsTheNodeUnderThePixelAndTheArrowsMoveItAlongItsAxisWithUndo() {
    MainWindow w(options());
    w.show();
    w.state().setColorMode(zbuf::ColorMode::Shaded);
    w.loadScene(kExamples + "/arm.gltf");
    QVERIFY(waitIdle(w));
    QVERIFY2(w.errorText().isEmpty(), qPrintable(w.errorText()));
    zbuf::ViewParams v = w.state().view();
    v.rx = -70, v.rz = 30, v.d1 = 4;
    w.applyView(v);
    w.state().setFrustumMode(zbuf::FrustumMode::Clip);
    w.redraw();
    QVERIFY(waitIdle(w));
    auto* tree = w.findChild<QTreeWidget*>("nodeTree");
    QVERIFY(tree);
    QCOMPARE(QTreeWidgetItemIterator(tree).operator*()->text(0), QString("arm"));
    int items = 0;
    for (QTreeWidgetItemIterator it(tree); *it; ++it) ++items;
    QCOMPARE(items, 8);

    // Select the elbow by clicking its forearm on the canvas.
    const int elbow = 4;
    QCOMPARE(QString::fromStdString(w.hierarchy().graph().nodes[elbow].name), QString("elbow"));
    const auto at = pixelOfNode(w, elbow);
    QVERIFY(at);
    QTest::mouseClick(w.canvas("color"), Qt::LeftButton, {}, *at);
    QCOMPARE(w.hierarchy().selected(), elbow);
    QCOMPARE(tree->currentItem()->text(0), QString("elbow"));

    // Drag the elbow's x arrow from its middle outward.
    w.findChild<QComboBox*>("tool")->setCurrentText("move");
    const zbuf::SceneGraph before = w.hierarchy().graph();
    const std::vector<std::uint8_t> pictureBefore = w.frame()->result.rgb;
    const zbuf::viewer::Gizmo g = w.selectedGizmo();
    const auto origin = w.widgetPoint(g.origin), tip = w.widgetPoint(g.origin + g.length * g.axes[0]);
    QVERIFY(origin && tip);
    const QPointF middle = (*origin + *tip) / 2;
    drag(w.canvas("color"), middle, middle + (*tip - *origin));  // one arrow length further
    QVERIFY(waitIdle(w));
    const zbuf::SceneGraph after = w.hierarchy().graph();
    // The elbow moved by about one arrow length along its own x axis, in world space.
    const glm::dvec3 moved = glm::dvec3(after.worldFromNode(elbow)[3]) - glm::dvec3(before.worldFromNode(elbow)[3]);
    QVERIFY2(std::abs(glm::length(moved) - g.length) < 0.05 * g.length, qPrintable(QString::number(glm::length(moved))));
    QVERIFY(glm::dot(glm::normalize(moved), g.axes[0]) > 0.999);
    // Only the elbow's own transform changed; what hangs below it moved with it.
    for (std::size_t n = 0; n < before.nodes.size(); ++n)
      if (int(n) != elbow) QVERIFY(after.nodes[n].transform == before.nodes[n].transform);
    QVERIFY(w.frame()->result.rgb != pictureBefore);
    // The number fields show the new translation.
    QVERIFY(std::abs(w.findChild<QDoubleSpinBox*>("node-tx")->value() - after.nodes[elbow].transform.translation.x) <
            1e-6);  // shown to six decimals

    // Undo restores the exact graph and picture; Redo the edited one.
    QTest::mouseClick(w.findChild<QPushButton*>("undo"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == before);
    QVERIFY(w.frame()->result.rgb == pictureBefore);
    QTest::keySequence(&w, QKeySequence::Redo);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == after);
  }

  void theTrackballAndTheRingsTurnTheSelectedNodeAndTypedNumbersAreExact() {
    MainWindow w(options());
    w.show();
    w.loadScene("arm:slices=16");
    QVERIFY(waitIdle(w));
    w.selectNode(3);  // the shoulder
    QVERIFY(waitIdle(w));
    w.findChild<QComboBox*>("tool")->setCurrentText("trackball");
    const zbuf::SceneGraph before = w.hierarchy().graph();
    const auto o = w.widgetPoint(w.selectedGizmo().origin);
    QVERIFY(o);
    drag(w.canvas("color"), *o + QPointF(-30, 10), *o + QPointF(40, -20), 12);
    QVERIFY(waitIdle(w));
    const zbuf::NodeTransform& turned = w.hierarchy().graph().nodes[3].transform;
    QVERIFY(!(turned == before.nodes[3].transform));
    QVERIFY(std::abs(glm::length(turned.rotation) - 1) < 1e-12);
    QCOMPARE(turned.translation, before.nodes[3].transform.translation);  // a turn, not a move

    // Key Z on the canvas keeps the next trackball drag to the node's z axis.
    QTest::keyClick(w.canvas("color"), Qt::Key_Z);
    QCOMPARE(w.findChild<QComboBox*>("constraint")->currentText(), QString("z"));
    const glm::dquat start = turned.rotation;
    drag(w.canvas("color"), *o + QPointF(-50, 30), *o + QPointF(50, 35), 10);
    QVERIFY(waitIdle(w));
    const glm::dquat end = w.hierarchy().graph().nodes[3].transform.rotation;
    // end = start composed with a turn about the node's own z (its local frame before the drag).
    const glm::dquat local = glm::inverse(start) * end;
    QVERIFY2(std::abs(local.x) < 1e-9 && std::abs(local.y) < 1e-9, "the constrained drag turned about another axis");

    // A ring drag with snapping turns in whole 15-degree steps.
    QTest::keyClick(w.canvas("color"), Qt::Key_N);
    w.findChild<QComboBox*>("tool")->setCurrentText("rotate");
    w.findChild<QCheckBox*>("snap")->setChecked(true);
    const zbuf::viewer::Gizmo g = w.selectedGizmo();
    // A point on one of the rings, found as a user finds it: where the ring is drawn.
    int axis = -1;
    QPointF grab;
    for (int a = 0; a < 3 && axis < 0; ++a)
      for (int i = 0; i < 48 && axis < 0; ++i) {
        const double t = 2 * 3.14159265358979 * i / 48;
        const glm::dvec3 p = g.origin + g.length * (std::cos(t) * g.axes[(a + 1) % 3] + std::sin(t) * g.axes[(a + 2) % 3]);
        const auto q = w.widgetPoint(p);
        if (q && zbuf::viewer::ringAt(w.frame()->request.job, g, *q, 2) == a) axis = a, grab = *q;
      }
    QVERIFY(axis >= 0);
    const glm::dquat ringStart = w.hierarchy().graph().nodes[3].transform.rotation;
    const QPointF around = *o + QTransform().rotate(-37).map(grab - *o);
    drag(w.canvas("color"), grab, around, 10);
    QVERIFY(waitIdle(w));
    const glm::dquat ringEnd = w.hierarchy().graph().nodes[3].transform.rotation;
    const double angle = glm::degrees(glm::angle(glm::normalize(ringEnd * glm::inverse(ringStart))));
    QVERIFY2(std::abs(angle - 15 * std::round(angle / 15)) < 1e-6, qPrintable(QString::number(angle)));

    // A typed translation is exact, and leaves the rotation as it was.
    auto* tx = w.findChild<QDoubleSpinBox*>("node-tx");
    tx->setFocus();
    tx->setValue(0.125);
    QMetaObject::invokeMethod(tx, "editingFinished");
    QVERIFY(waitIdle(w));
    QCOMPARE(w.hierarchy().graph().nodes[3].transform.translation.x, 0.125);
    QVERIFY(w.hierarchy().graph().nodes[3].transform.rotation == ringEnd);

    // Undo all the way back restores the exact start.
    for (int i = 0; i < 10 && w.hierarchy().canUndo(); ++i) QTest::keySequence(&w, QKeySequence::Undo);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == before);
  }

  void anEditedHierarchyIsSavedAsGltfThatZbufRendersAsTheWindowShowsIt() {
    QTemporaryDir dir;
    MainWindow w(options());
    w.show();
    w.loadScene("arm:slices=16");
    QVERIFY(waitIdle(w));
    zbuf::NodeTransform t = w.hierarchy().graph().nodes[4].transform;
    t.rotation = glm::angleAxis(glm::radians(-30.0), glm::dvec3(0, 1, 0));
    w.selectNode(4);
    auto* ry = w.findChild<QDoubleSpinBox*>("node-ry");
    ry->setValue(-30);
    QMetaObject::invokeMethod(ry, "editingFinished");
    QVERIFY(waitIdle(w));
    const QString path = dir.filePath("edited.glb");
    QVERIFY2(w.saveHierarchy(path), qPrintable(w.errorText()));
    const zbuf::SceneGraph saved = zbuf::loadHierarchy(path.toStdString());
    QCOMPARE(saved.nodes.size(), w.hierarchy().graph().nodes.size());
    QVERIFY(std::abs(std::abs(glm::dot(saved.nodes[4].transform.rotation, t.rotation)) - 1) < 1e-6);
    // The window's command line names the saved file now, and draws the window's picture.
    const QString png = dir.filePath("cli.png");
    QVERIFY2(w.commandLine().contains(path), qPrintable(w.commandLine()));
    QCOMPARE(runShell(withExe(w.commandLine()) + " -o '" + png + "'"), 0);
    int iw = 0, ih = 0;
    const std::vector<std::uint8_t> cli = zbuf::readRgb8(png.toStdString(), iw, ih);
    QString why;
    QVERIFY2(sameImage(w.canvas("color")->image(), iw, ih, cli, why), qPrintable(why));
    // A bad name is reported in the window, and nothing is written.
    QVERIFY(!w.saveHierarchy(dir.filePath("edited.obj")));
    QVERIFY(w.errorText().contains("expected a .gltf or .glb"));
  }

  void theTriangleUnderAPixelIsKnownInMaterialModeAndWithSamplesToo() {
    MainWindow w(options());
    w.show();
    w.state().setColorMode(zbuf::ColorMode::Material);
    w.state().setSamples(4);
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    const zbuf::viewer::Frame& f = *w.frame();
    // Not drawn with the frame (its colours name no triangle): only when first asked for.
    QVERIFY(!f.triangleIdsKnown());
    QVERIFY2(w.findChild<QLabel*>("time")->text().contains("triangle ids drawn when a pixel is inspected"),
             qPrintable(w.findChild<QLabel*>("time")->text()));
    // The ids come from an unshifted id render: they match a plain id-mode render.
    const zbuf::RenderRequest& r = f.request;
    const std::vector<std::uint32_t> ids = zbuf::triangleColors(r.soup(), zbuf::ColorMode::Id);
    const zbuf::RenderResult plain = zbuf::renderSoftware(r.soup(), ids, r.job);
    const std::vector<std::uint32_t>& drawn = f.triangleIds();
    QVERIFY(f.triangleIdsKnown());
    QCOMPARE(drawn.size(), std::size_t(r.job.width) * std::size_t(r.job.height));
    std::size_t covered = 0;
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      const std::uint32_t c = std::uint32_t(plain.rgb[3 * k]) << 16 | std::uint32_t(plain.rgb[3 * k + 1]) << 8 | plain.rgb[3 * k + 2];
      QCOMPARE(drawn[k], c);  // id colour = index + 1
      covered += c != 0;
    }
    QVERIFY(covered > 0);
    // Inspecting a pixel names the triangle the ids give it.
    for (std::size_t k = 0; k < drawn.size(); ++k)
      if (drawn[k] != 0) {
        const int x = int(k % std::size_t(r.job.width)), y = int(k / std::size_t(r.job.width));
        w.inspectPixel(x, y);
        const QString text = w.findChild<QLabel*>("pixelInfo")->text();
        QVERIFY2(text.contains(QString("zbuf: triangle %1").arg(drawn[k] - 1)), qPrintable(text));
        break;
      }
  }

  void theNewestRequestWinsWhenSlidersMoveFasterThanRedraws() {
    zbuf::viewer::ViewerOptions o = options();
    o.autoRedraw = true;
    MainWindow w(o);
    w.show();
    w.state().setCanvasSize(640, 480);
    w.loadScene("random:200000:seed=5");
    QVERIFY(waitIdle(w));
    QSlider* track = slider(w, "ry")->slider();
    track->setFocus();
    for (int i = 0; i < 25; ++i) QTest::keyClick(track, Qt::Key_PageUp);
    QVERIFY(waitIdle(w));
    const zbuf::viewer::Frame& f = *w.frame();
    QCOMPARE(f.request.view.ry, w.state().view().ry);
    const zbuf::RenderResult expected = zbuf::renderSoftware(f.request.soup(), f.request.colors(), f.request.passes);
    QString why;
    QVERIFY2(sameImage(w.canvas("color")->image(), expected.width, expected.height, expected.rgb, why), qPrintable(why));
  }

  void aLongSupersampledRedrawSaysHowManyPassesAreDoneAndDrawsWhatZbufRenderDraws() {
    MainWindow w(options());
    w.show();
    w.state().setCanvasSize(400, 300);
    w.loadScene("random:300000:seed=2");
    QVERIFY(waitIdle(w));
    w.state().setSamples(66);
    // The time line while it renders, read as often as the event loop lets it run.
    QStringList seen;
    w.redraw();
    for (QElapsedTimer t; !t.isValid() || (!w.idle() && t.elapsed() < 60000);) {
      if (!t.isValid()) t.start();
      QTest::qWait(2);
      const QString text = w.findChild<QLabel*>("time")->text();
      if (text.startsWith("rendering: ") && (seen.isEmpty() || seen.back() != text)) seen << text;
    }
    QVERIFY(w.idle());
    QVERIFY2(!seen.isEmpty(), "no progress was shown while 66 passes of 300,000 triangles were drawn");
    int last = 0;
    for (const QString& text : seen) {  // "rendering: K of 66 sample passes done, T ms so far"
      const int k = text.section(' ', 1, 1).toInt();
      QVERIFY2(k > last && k <= 66 && text.contains(" of 66 sample passes done"), qPrintable(text));
      last = k;
    }
    const zbuf::viewer::Frame& f = *w.frame();
    QCOMPARE(f.passesDone, 66);
    const zbuf::RenderResult expected = zbuf::renderSoftware(f.request.soup(), f.request.colors(), f.request.passes);
    QString why;
    QVERIFY2(sameImage(w.canvas("color")->image(), expected.width, expected.height, expected.rgb, why), qPrintable(why));

    // A redraw asked for while one is between its passes: the first stops there, unseen.
    QSignalSpy shown(&w, &MainWindow::frameShown);
    w.redraw();
    QVERIFY(QTest::qWaitFor([&] { return w.findChild<QLabel*>("time")->text().startsWith("rendering: "); }, 60000));
    zbuf::ViewParams turned = w.state().view();
    turned.ry += 30;
    w.applyView(turned);
    w.redraw();
    QVERIFY(waitIdle(w));
    QCOMPARE(shown.count(), 1);
    QCOMPARE(w.frame()->request.view.ry, turned.ry);
  }

  void aShortSupersampledRedrawReportsNoPassesToTheWindowALongOneReportsThem() {
    // Each report wakes the GUI thread; a redraw over in milliseconds sends none (render_worker.cpp).
    MainWindow w(options());
    w.state().setCanvasSize(400, 300);
    w.loadScene(kScene);
    QVERIFY(waitIdle(w));
    w.state().setSamples(8);
    zbuf::viewer::RenderWorker worker;
    QSignalSpy frames(&worker, &zbuf::viewer::RenderWorker::frameReady);
    QSignalSpy reports(&worker, &zbuf::viewer::RenderWorker::passDone);
    zbuf::viewer::RenderTask task;
    task.request = w.state().request();
    task.threads = 2;
    worker.submit(task);
    QVERIFY(frames.wait(30000));
    QCOMPARE(frames.count(), 1);
    const auto shortFrame = frames.takeFirst().at(0).value<std::shared_ptr<const zbuf::viewer::Frame>>();
    QVERIFY2(shortFrame->redrawMs < 100, "the example's 8-sample redraw took a tenth of a second: not a short one");
    QCOMPARE(reports.count(), 0);

    w.loadScene("random:300000:seed=2");
    QVERIFY(waitIdle(w));
    w.state().setSamples(66);
    task.request = w.state().request();
    worker.submit(task);
    QVERIFY(frames.wait(60000));
    const auto longFrame = frames.takeFirst().at(0).value<std::shared_ptr<const zbuf::viewer::Frame>>();
    QVERIFY2(longFrame->redrawMs >= 200, "66 passes of 300,000 triangles took under 0.2 s: not a long redraw");
    QVERIFY(reports.count() > 0);
    int last = 0;
    for (const QList<QVariant>& r : reports) {  // passes in order, each past the first tenth of a second
      const int done = r.at(1).toInt();
      QVERIFY(done > last && done <= 66);
      QCOMPARE(r.at(2).toInt(), 66);
      last = done;
    }
  }

  void aRedrawPressLaysNothingOutWhileTheRenderRuns() {
    // The time line and the "out of date" note change at every press. In a layout, each change
    // laid the window out again up to the main window (and started a geometry animation of its
    // central widget), on the GUI thread beside the render (viewer/steady_label.h).
    MainWindow w(options());
    w.resize(1100, 700);
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    w.state().setSamples(8);
    auto* redraw = w.findChild<QPushButton*>("redraw");
    for (int settle = 0; settle < 3; ++settle) {  // the first frames size the boxes
      QTest::mouseClick(redraw, Qt::LeftButton);
      QVERIFY(waitIdle(w));
    }
    struct LayoutCounter : QObject {
      const MainWindow* window;
      int duringRender = 0;
      explicit LayoutCounter(const MainWindow* w) : window(w) {}
      bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::LayoutRequest && !window->idle()) ++duringRender;
        return false;
      }
    } counter(&w);
    w.installEventFilter(&counter);
    w.findChild<QSplitter*>("splitter")->installEventFilter(&counter);
    for (int press = 0; press < 10; ++press) {
      QTest::mouseClick(redraw, Qt::LeftButton);
      QVERIFY(waitIdle(w));
    }
    QCOMPARE(counter.duringRender, 0);
    auto* time = w.findChild<QLabel*>("time");
    QVERIFY(time->text().startsWith("Redraw: "));
    // Its box still holds the whole text.
    QVERIFY(time->height() >= time->heightForWidth(time->width()));
  }

  void progressiveRefinementShowsEachPassThenTheAverage() {
    zbuf::viewer::ViewerOptions o = options();
    o.progressive = true;
    MainWindow w(o);
    w.show();
    w.state().setSamples(4);
    QSignalSpy shown(&w, &MainWindow::frameShown);
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    int partial = 0, final = 0;
    for (const QList<QVariant>& s : shown) (s.at(0).toBool() ? final : partial)++;
    QCOMPARE(partial, 3);
    QCOMPARE(final, 1);
    const zbuf::RenderRequest& r = w.frame()->request;
    const zbuf::RenderResult expected = zbuf::renderSoftware(r.soup(), r.colors(), r.passes);
    QString why;
    QVERIFY2(sameImage(w.canvas("color")->image(), expected.width, expected.height, expected.rgb, why), qPrintable(why));
  }

  void shortcutsDoWhatTheButtonsDo() {
    MainWindow w(options());
    w.show();
    QVERIFY(QTest::qWaitForWindowActive(&w) || true);
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    const std::uint64_t serial = w.frame()->serial;
    QTest::keyClick(&w, Qt::Key_F5);
    QVERIFY(waitIdle(w));
    QVERIFY(w.frame()->serial > serial);
    slider(w, "rz")->slider()->setFocus();
    QTest::keyClick(slider(w, "rz")->slider(), Qt::Key_PageUp);
    QVERIFY(w.state().view().rz != 0);
    QTest::keyClick(&w, Qt::Key_0, Qt::ControlModifier);  // Reset view
    QCOMPARE(w.state().view().rz, 0.0);
    QApplication::clipboard()->clear();
    QTest::keyClick(&w, Qt::Key_C, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(QApplication::clipboard()->text(), w.commandLine());
  }

  void aDroppedSceneAndCameraLoadTogether() {
    MainWindow w(options());
    w.show();
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(kScene), QUrl::fromLocalFile(kCamera)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &drop);
    QVERIFY(waitIdle(w));
    QCOMPARE(QString::fromStdString(w.state().scene()->source), kScene);
    QCOMPARE(QString::fromStdString(w.state().cameraFile()), kCamera);
    // Both are remembered as recent files, for the next window too.
    const QStringList recent = QSettings().value("recent").toStringList();
    QVERIFY(recent.contains(kScene) && recent.contains(kCamera));
  }

  void savedImageDepthAndCameraReadBack() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    slider(w, "ry")->slider()->setFocus();
    for (int i = 0; i < 3; ++i) QTest::keyClick(slider(w, "ry")->slider(), Qt::Key_PageUp);
    QTest::keyClick(&w, Qt::Key_F5);
    QVERIFY(waitIdle(w));
    QTemporaryDir dir;
    QVERIFY(w.saveImage(dir.filePath("c.png")));
    QVERIFY(w.saveDepth(dir.filePath("d.exr")));
    QVERIFY(w.saveDepth(dir.filePath("d.png")));
    int iw = 0, ih = 0;
    QString why;
    QVERIFY2(sameImage(w.canvas("color")->image(), iw = w.frame()->result.width, ih = w.frame()->result.height,
                       zbuf::readRgb8(dir.filePath("c.png").toStdString(), iw, ih), why), qPrintable(why));
    QVERIFY(zbuf::readImage(dir.filePath("d.exr").toStdString()).pixels == w.frame()->result.depth);
    QVERIFY2(sameImage(w.canvas("depth")->image(), iw, ih, zbuf::readRgb8(dir.filePath("d.png").toStdString(), iw, ih), why),
             qPrintable(why));
    // The saved camera gives the same view with no slider moved (up to float32 camera fields).
    const zbuf::ViewMatrices before = zbuf::makeViewMatrices(w.state().view(), w.state().camera());
    QVERIFY(w.saveCamera(dir.filePath("v.cam")));
    w.loadCamera(dir.filePath("v.cam"));
    QVERIFY(waitIdle(w));
    QVERIFY2(w.errorText().isEmpty(), qPrintable(w.errorText()));
    QCOMPARE(w.state().view().ry, 0.0);
    const zbuf::ViewMatrices after = zbuf::makeViewMatrices(w.state().view(), w.state().camera());
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        QVERIFY2(std::abs(before.eyeFromWorld[c][r] - after.eyeFromWorld[c][r]) < 1e-5,
                 qPrintable(QString("V[%1][%2]: %3 vs %4").arg(c).arg(r).arg(before.eyeFromWorld[c][r]).arg(after.eyeFromWorld[c][r])));
    // A folder that cannot be written is an error in the window, not a crash.
    QVERIFY(!w.saveImage("/nonexistent-folder/c.png"));
    QVERIFY(w.errorText().contains("c.png"));
  }

  void theWindowLayoutIsRememberedBetweenRuns() {
    {
      MainWindow w(options());
      w.show();
      w.resize(1111, 777);
      QVERIFY(w.close());
    }
    MainWindow again(options());
    QCOMPARE(again.size(), QSize(1111, 777));
  }

  void aMillionTrianglesLoadOffTheGuiThreadAndTheOldPictureStaysWhole() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    const QImage picture = w.canvas("color")->image();
    w.loadScene("random:1000000:seed=2");
    // While it loads, the window answers: events are processed, a click lands, and the
    // canvas still shows the last whole picture.
    int answered = 0;
    QCheckBox* progressive = w.findChild<QCheckBox*>("progressive");
    while (!w.idle() && answered < 100000) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
      if (answered++ == 0) {
        QVERIFY(w.findChild<QProgressBar*>("progress")->isVisible());
        QTest::mouseClick(progressive, Qt::LeftButton);
        QVERIFY(progressive->isChecked());
        QCOMPARE(w.canvas("color")->image(), picture);
      }
      QThread::msleep(5);
    }
    QVERIFY(waitIdle(w, 120000));
    QCOMPARE(w.frame()->result.counts.input, std::uint64_t(1000000));
  }

#ifdef ZBUF_HAVE_REFERENCE
  void theComparisonOfSmoothShadingIsZbufRendersPictureAndOpenGLsWithinOne() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    auto* colours = w.findChild<QComboBox*>("colorMode");
    auto* shading = w.findChild<QComboBox*>("shading");
    QVERIFY(colours && shading);
    colours->setFocus();
    colours->setCurrentText("material");
    shading->setFocus();
    QTest::keyClick(shading, Qt::Key_Down);  // flat -> smooth, as the keyboard picks it
    QCOMPARE(shading->currentText(), QString("smooth"));
    QVERIFY(w.state().shading() == zbuf::Shading::Smooth);
    QVERIFY2(w.commandLine().contains("--shading smooth"), qPrintable(w.commandLine()));
    w.redraw();
    QVERIFY(waitIdle(w));
    QString why;
    QVERIFY2(canvasMatchesItsCommandLine(w, why), qPrintable(why));
    // The lamp's per-vertex materials make colours that vary inside its triangles.
    QCOMPARE(w.frame()->request.colors().size(), 3 * w.frame()->request.soup().size());
    QTest::mouseClick(w.findChild<QCheckBox*>("compare"), Qt::LeftButton);  // redraws
    QVERIFY(waitIdle(w));
    const zbuf::viewer::Frame& f = *w.frame();
    QVERIFY2(f.comparison, f.error.c_str());
    const zbuf::Comparison& c = f.comparison->comparison;
    QVERIFY2(c.passed, c.verdict.c_str());
    QCOMPARE(c.realErrors(), std::uint64_t(0));
    QVERIFY2(QString::fromStdString(c.verdict).contains("smooth colours"), c.verdict.c_str());
    QVERIFY(c.maxChannelDifference <= 1);
  }

  void theComparisonCanvasesAgreeWithZbufReferenceAndZbufCompare() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    slider(w, "rx")->slider()->setFocus();
    QTest::keyClick(slider(w, "rx")->slider(), Qt::Key_PageUp);
    QTest::mouseClick(w.findChild<QCheckBox*>("compare"), Qt::LeftButton);  // redraws
    QVERIFY(waitIdle(w));
    const zbuf::viewer::Frame& f = *w.frame();
    QVERIFY2(f.comparison, f.error.c_str());
    QVERIFY(w.canvas("gl")->isVisible() && w.canvas("mask")->isVisible());
    const zbuf::Comparison& cf = f.comparison->comparison;
    QVERIFY(QString::fromStdString(f.comparison->theirs.renderer).contains("llvmpipe"));

    // The OpenGL canvas is what `zbuf reference` draws for the same command line.
    QTemporaryDir dir;
    QString command = withExe(w.commandLine());
    command.replace(" render ", " reference ");
    const QString gl = dir.filePath("gl.png"), ours = dir.filePath("ours.png");
    QCOMPARE(runShell(command + " --driver llvmpipe -o " + gl), 0);
    int gw = 0, gh = 0;
    const std::vector<std::uint8_t> glRgb = zbuf::readRgb8(gl.toStdString(), gw, gh);
    QString why;
    QVERIFY2(sameImage(w.canvas("gl")->image(), gw, gh, glRgb, why), qPrintable(why));

    // The mask and the counts are the harness's comparison of the two renders, and
    // `zbuf compare` of the two pictures agrees on which pixels differ.
    const zbuf::RenderRequest& r = f.request;
    const zbuf::RenderResult theirs = zbuf::renderReference(r.soup(), r.colors(), r.passes, zbuf::ReferenceDriver::Llvmpipe);
    const zbuf::CompareGeometry geometry{&r.scene->soup, r.colorMode, r.job};
    const zbuf::Comparison c = zbuf::compare(f.result, theirs,
                                             zbuf::barFor(zbuf::ReferenceDriver::Llvmpipe, r.depthFormat).tolerances, &geometry);
    QVERIFY2(sameImage(w.canvas("mask")->image(), c.width, c.height, c.mask, why), qPrintable(why));
    QCOMPARE(cf.edge, c.edge);
    QCOMPARE(cf.realErrors(), c.realErrors());
    QCOMPARE(cf.matching, c.matching);
    QVERIFY(w.findChild<QLabel*>("compareCounts")->text().contains(QString("%1 of %2 pixels match").arg(c.matching).arg(c.pixels)));
    QVERIFY(w.saveImage(ours));
    const int expected = c.failingPixels == 0 ? 0 : 1;
    QCOMPARE(runShell(QString(ZBUF_EXE) + " compare " + ours + " " + gl), expected);

    // A pixel's OpenGL side and class are shown.
    QTest::mouseClick(w.canvas("color"), Qt::LeftButton, {}, QPoint(f.result.width / 2, f.result.height / 2));
    QVERIFY2(w.pixelInfo().contains("OpenGL: colour #") && w.pixelInfo().contains("Comparison: "), qPrintable(w.pixelInfo()));
  }
#endif

  void aVertexDraggedInTheFrontViewMovesInItsPlaneAndATriangleMovesWholeAndBothUndo() {
    MainWindow w(options());
    w.show();
    w.loadScene("grid:4x4");
    QVERIFY(waitIdle(w));
    w.setEditViews(true, zbuf::EditView::Front, zbuf::EditView::Side);
    QVERIFY(waitIdle(w));
    QVERIFY(w.editFrame(1) && w.editFrame(2));
    w.findChild<QComboBox*>("tool")->setCurrentText("vertex");
    const zbuf::SceneGraph original = w.hierarchy().graph();
    const std::vector<std::uint8_t> frontBefore = w.editFrame(1)->result.rgb, mainBefore = w.frame()->result.rgb;

    // The grid's centre vertex, a corner of six triangles, dragged right and up in the front view.
    const zbuf::VertexRef centre = [&] {
      const zbuf::PolySet& ps = *zbuf::polySetOf(original, {1, 0, 0});
      for (std::uint32_t i = 0; i < ps.positions.size(); ++i)
        if (ps.positions[i] == glm::vec3(0)) return zbuf::VertexRef{1, 0, i};
      return zbuf::VertexRef{};
    }();
    const zbuf::RenderJob front = w.editFrame(1)->request.job;
    const auto at = zbuf::windowPoint(front, zbuf::worldPosition(original, centre));
    QVERIFY(at);
    const QPointF from(at->x + 2, at->y - 1);  // a little off: picking takes the nearest within 6 pixels
    drag(w.canvas("edit1"), from, from + QPointF(30, -20));
    QVERIFY(waitIdle(w));
    const zbuf::SceneGraph moved = w.hierarchy().graph();
    const glm::dvec3 expected = zbuf::planeOffset(front, *at, 30, -20);
    QVERIFY(expected.x > 0 && expected.y > 0 && expected.z == 0);
    const std::vector<zbuf::VertexRef> shared = zbuf::sharedVertices(original, centre);
    QCOMPARE(int(shared.size()), 6);
    for (const zbuf::VertexRef& v : shared) {
      const glm::dvec3 d = zbuf::worldPosition(moved, v) - zbuf::worldPosition(original, v);
      QVERIFY2(glm::length(d - expected) < 1e-5, qPrintable(QString("%1 %2 %3").arg(d.x).arg(d.y).arg(d.z)));
    }
    QVERIFY(w.editFrame(1)->result.rgb != frontBefore);  // every view shows the edit
    QVERIFY(w.frame()->result.rgb != mainBefore);
    // Eight moves: the first rebuilt the scene, the other seven patched one (after copying it
    // when the renders still held every scene).
    const zbuf::EditedScene::Counts& updates = w.editUpdates();
    QCOMPARE(int(updates.rebuilt[std::size_t(zbuf::RebuildReason::FirstScene)]), 1);
    QCOMPARE(int(updates.patched + updates.copied), 7);
    QVERIFY2(w.editPanel()->status().contains("Moved 6 vertices"), qPrintable(w.editPanel()->status()));
    keepForDocs(w, "editing.png");

    // A press inside a triangle, away from its vertices, moves the whole triangle.
    const std::shared_ptr<const zbuf::viewer::Frame> held = w.editFrame(1);  // the view redraws during the drag
    const zbuf::viewer::Frame& f = *held;
    zbuf::FrameBuffers buffers{&f.request.job, &f.triangleIds(), &f.result.depth, f.request.scene.get()};
    std::optional<QPointF> inside;
    std::optional<std::array<zbuf::VertexRef, 3>> triangle;
    for (int y = 10; y < f.result.height && !inside; y += 3)
      for (int x = 10; x < f.result.width && !inside; x += 3) {
        const auto t = zbuf::triangleAt(buffers, x, y);
        if (!t || zbuf::pickVertex(buffers, moved, x + 0.5, y + 0.5, 6)) continue;
        triangle = zbuf::triangleVertices(*f.request.scene, moved, *t);
        inside = QPointF(x + 0.5, y + 0.5);
      }
    QVERIFY(inside && triangle);
    drag(w.canvas("edit1"), *inside, *inside + QPointF(-15, 0));
    QVERIFY(waitIdle(w));
    const zbuf::SceneGraph movedTriangle = w.hierarchy().graph();
    const glm::dvec3 left = zbuf::planeOffset(f.request.job, {inside->x(), inside->y(), 0.5}, -15, 0);
    for (const zbuf::VertexRef& v : *triangle)
      QVERIFY(glm::length(zbuf::worldPosition(movedTriangle, v) - zbuf::worldPosition(moved, v) - left) < 1e-5);

    // Undo both, with the panel's button and the key; redo one.
    QTest::mouseClick(w.findChild<QPushButton*>("undo"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == moved);
    QTest::keySequence(&w, QKeySequence::Undo);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == original);
    QVERIFY(w.editFrame(1)->result.rgb == frontBefore);
    QVERIFY(w.frame()->result.rgb == mainBefore);
    QTest::keySequence(&w, QKeySequence::Redo);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == moved);

    // In the side view the flat grid is edge-on and covers no pixel; its outline shows where the
    // vertices are, and a drag there still moves the one nearest the eye (on +x), up.
    const zbuf::RenderJob side = w.editFrame(2)->request.job;
    const auto edge = zbuf::windowPoint(side, {1, 1, 0});
    QVERIFY(edge);
    const zbuf::SceneGraph beforeSide = w.hierarchy().graph();
    drag(w.canvas("edit2"), QPointF(edge->x, edge->y + 2), QPointF(edge->x, edge->y - 18));
    QVERIFY(waitIdle(w));
    const glm::dvec3 up = zbuf::planeOffset(side, *edge, 0, -20);
    QVERIFY(up.y > 0 && up.x == 0);
    bool movedUp = false;
    for (std::uint32_t i = 0; i < std::get<zbuf::PolySet>(beforeSide.nodes[1].geometry[0].shape).positions.size(); ++i) {
      const zbuf::VertexRef v{1, 0, i};
      const glm::dvec3 d = zbuf::worldPosition(w.hierarchy().graph(), v) - zbuf::worldPosition(beforeSide, v);
      if (glm::length(d) == 0) continue;
      QVERIFY(glm::length(zbuf::worldPosition(beforeSide, v) - glm::dvec3(1, 1, 0)) < 1e-6);  // only that corner
      QVERIFY(glm::length(d - up) < 1e-5);
      movedUp = true;
    }
    QVERIFY(movedUp);
    QTest::keySequence(&w, QKeySequence::Undo);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == moved);

    // Saved back to Composer and read again: the moved vertex is where the drag put it.
    QTemporaryDir dir;
    const QString path = dir.filePath("edited.sc");
    QVERIFY2(w.saveScene(path), qPrintable(w.errorText()));
    const zbuf::Scene back = zbuf::loadScene(path.toStdString());
    const auto& backPositions = std::get<zbuf::PolySet>(back.objects.at(0).shape).positions;
    QVERIFY(glm::length(glm::dvec3(backPositions.at(centre.vertex)) - expected) < 1e-5);
  }

  void aTriangleSquashedToZeroAreaByADragIsCountedNamedAndUndone() {
    MainWindow w(options());
    w.show();
    w.loadScene("grid:1x1");  // triangles (a, b, c) and (a, c, d)
    QVERIFY(waitIdle(w));
    w.setEditViews(true, zbuf::EditView::Front, zbuf::EditView::Top);
    QVERIFY(waitIdle(w));
    w.findChild<QComboBox*>("tool")->setCurrentText("vertex");
    w.findChild<QCheckBox*>("moveApart")->setChecked(true);
    const zbuf::SceneGraph original = w.hierarchy().graph();
    const zbuf::PolySet& ps = *zbuf::polySetOf(original, {1, 0, 0});
    // Drag the first triangle's b (vertex 1) exactly onto its a (vertex 0), alone.
    const zbuf::RenderJob front = w.editFrame(1)->request.job;
    const auto a = zbuf::windowPoint(front, glm::dvec3(ps.positions[0])), b = zbuf::windowPoint(front, glm::dvec3(ps.positions[1]));
    QVERIFY(a && b);
    drag(w.canvas("edit1"), QPointF(b->x, b->y), QPointF(a->x, a->y));
    QVERIFY(waitIdle(w));
    QVERIFY(zbuf::polySetOf(w.hierarchy().graph(), {1, 0, 1})->positions[1] == ps.positions[0]);
    QVERIFY2(w.editPanel()->status().contains("1 degenerate triangle (zero area, not drawn): the first is triangle 0"),
             qPrintable(w.editPanel()->status()));
    QCOMPARE(w.frame()->result.counts.degenerate3d, std::uint64_t(1));
    QTest::keySequence(&w, QKeySequence::Undo);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == original);
    QVERIFY(!w.editPanel()->status().contains("degenerate"));
    QCOMPARE(w.frame()->result.counts.degenerate3d, std::uint64_t(0));
  }

  void aPaintStrokeColoursTheVisibleVerticesUnderItLeavesHiddenOnesAloneAndUndoes() {
    MainWindow w(options());
    w.show();
    w.loadScene("sphere:24x12");
    QVERIFY(waitIdle(w));
    w.findChild<QComboBox*>("tool")->setCurrentText("paint");
    QVERIFY(waitIdle(w));
    QVERIFY(w.state().colorMode() == zbuf::ColorMode::Material);  // painted colours are materials
    w.editPanel()->setBrushColor({1, 0, 0});
    w.findChild<QDoubleSpinBox*>("brushSize")->setValue(20);
    const zbuf::SceneGraph original = w.hierarchy().graph();
    const std::vector<std::uint8_t> before = w.frame()->result.rgb;
    // Across the middle of the sphere as the perspective canvas shows it (the eye on +z).
    const QPointF centre(w.frame()->result.width / 2.0, w.frame()->result.height / 2.0);
    drag(w.canvas("color"), centre - QPointF(30, 0), centre + QPointF(30, 0), 12);
    QVERIFY(waitIdle(w));
    const zbuf::Object& o = w.hierarchy().graph().nodes[1].geometry[0];
    const zbuf::PolySet& ps = std::get<zbuf::PolySet>(o.shape);
    QVERIFY(ps.materialBinding == zbuf::MaterialBinding::PerVertex);
    int painted = 0, hiddenPainted = 0, red = 0;
    for (std::uint32_t i = 0; i < ps.positions.size(); ++i) {
      const glm::vec3 c = o.materials[std::size_t(ps.materialIndices[i])].diffColor;
      if (c == zbuf::Material{}.diffColor) continue;
      ++painted;
      if (ps.positions[i].z < 0) ++hiddenPainted;  // the far side of the sphere
      if (c.r > 0.99f && c.g < 0.01f) ++red;
    }
    QVERIFY2(painted > 10, qPrintable(QString::number(painted)));
    QCOMPARE(hiddenPainted, 0);
    QVERIFY(red > 0);
    QVERIFY(w.frame()->result.rgb != before);
    QVERIFY2(w.editPanel()->status().contains(QString("Painted %1 vertices").arg(painted)),
             qPrintable(w.editPanel()->status()));
    keepForDocs(w, "painting.png");

    // Saved as PLY with vertex colours, and as Composer per-vertex materials.
    QTemporaryDir dir;
    QVERIFY2(w.saveScene(dir.filePath("painted.ply")), qPrintable(w.errorText()));
    std::ifstream ply(dir.filePath("painted.ply").toStdString());
    std::string header, line;
    while (std::getline(ply, line) && line != "end_header") header += line + "\n";
    const bool colours = header.find("property uchar red") != std::string::npos ||
                         header.find("property float r\n") != std::string::npos;
    QVERIFY2(header.find("element vertex") != std::string::npos && colours, header.c_str());
    QVERIFY2(w.saveScene(dir.filePath("painted.sc"), true), qPrintable(w.errorText()));
    const zbuf::Scene back = zbuf::loadScene(dir.filePath("painted.sc").toStdString());
    const zbuf::Object& b = back.objects.at(0);
    const zbuf::PolySet& bps = std::get<zbuf::PolySet>(b.shape);
    QVERIFY(bps.materialBinding == zbuf::MaterialBinding::PerVertex);
    for (std::uint32_t i = 0; i < bps.positions.size(); ++i)
      QVERIFY(b.materials[std::size_t(bps.materialIndices[i])].diffColor ==
              o.materials[std::size_t(ps.materialIndices[i])].diffColor);

    // Undo takes the whole stroke back.
    QTest::mouseClick(w.findChild<QPushButton*>("undo"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QVERIFY(w.hierarchy().graph() == original);
    QVERIFY(w.frame()->result.rgb == before);

    // Closing with an edit not saved asks first: Cancel keeps the window, Discard closes it.
    QTest::keySequence(&w, QKeySequence::Redo);
    QVERIFY(waitIdle(w));
    auto answer = [](QMessageBox::StandardButton button, bool* asked) {
      QTimer::singleShot(100, [button, asked] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
          *asked = box->text().contains("not saved");
          box->button(button)->click();
        }
      });
    };
    bool asked = false;
    answer(QMessageBox::Cancel, &asked);
    QVERIFY(!w.close());
    QVERIFY(asked);
    QVERIFY(w.isVisible());
    asked = false;
    answer(QMessageBox::Discard, &asked);
    QVERIFY(w.close());
    QVERIFY(asked);
  }

  // D1 of the viewer issue: a scene painted in part, saved in every format the window writes,
  // draws in zbuf render (from the saved file, with the window's view) the picture the canvas
  // shows: every painted and every unpainted vertex keeps its colour.
  void aPartlyPaintedSceneSavedInEveryFormatDrawsInZbufRenderAsTheCanvasShowsIt() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    w.findChild<QComboBox*>("tool")->setCurrentText("paint");
    w.findChild<QComboBox*>("shading")->setCurrentText("smooth");
    QVERIFY(waitIdle(w));
    w.editPanel()->setBrushColor({1, 0, 0});
    w.findChild<QDoubleSpinBox*>("brushSize")->setValue(60);
    const QPointF centre(w.frame()->result.width / 2.0, w.frame()->result.height / 2.0);
    drag(w.canvas("color"), centre - QPointF(40, 0), centre + QPointF(40, 0), 8);
    QVERIFY(waitIdle(w));
    int paintedObjects = 0, plainObjects = 0;
    for (const zbuf::SceneNode& n : w.hierarchy().graph().nodes)
      for (const zbuf::Object& o : n.geometry) {
        const auto* ps = std::get_if<zbuf::PolySet>(&o.shape);
        (ps && ps->materialBinding == zbuf::MaterialBinding::PerVertex ? paintedObjects : plainObjects) += 1;
      }
    QVERIFY2(paintedObjects > 0 && plainObjects > 0, qPrintable(QString("%1 painted, %2 not").arg(paintedObjects).arg(plainObjects)));
    const QString command = w.commandLine();
    const QString scene = QString::fromStdString(zbuf::renderArguments(w.state())[0]);
    QVERIFY(command.contains(scene));
    QTemporaryDir dir;
    for (const auto& [name, binary] : std::vector<std::pair<QString, bool>>{
             {"painted.ply", false}, {"painted-binary.ply", true}, {"painted.gltf", false}, {"painted.glb", false},
             {"painted.sc", false}, {"painted-binary.sc", true}}) {
      const QString file = dir.filePath(name);
      QVERIFY2(w.saveScene(file, binary), qPrintable(name + ": " + w.errorText()));
      // The saved file is the scene's source now: the window's own command line reloads it.
      const QString reload = w.commandLine();
      QVERIFY2(reload.contains(file) && !reload.contains(scene), qPrintable(reload));
      // PLY holds colours as 8-bit channels (uchar red, green, blue), so a material of 0.3
      // comes back as 77/255: one level either way is the format's, no more.
      const int tolerance = name.endsWith(".ply") ? 1 : 0;
      QString why;
      QVERIFY2(canvasMatchesItsCommandLine(w, why, reload, tolerance), qPrintable(name + ": " + why));
    }
  }

  // D2 of the viewer issue: after an edit, Copy command line says that the edits are in no
  // file and offers to save them; saved, the copied command draws the canvas.
  void copyCommandLineAfterAnEditOffersToSaveAndTheCopiedCommandDrawsTheCanvas() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    w.selectNode(1);
    zbuf::NodeTransform t = w.hierarchy().graph().nodes[1].transform;
    t.translation.x += 0.5;
    auto* tx = w.findChild<QDoubleSpinBox*>("node-tx");
    tx->setFocus();
    tx->selectAll();
    QTest::keyClicks(tx, QString::number(t.translation.x, 'g', 17));
    QTest::keyClick(tx, Qt::Key_Return);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.hierarchy().graph().nodes[1].transform.translation.x, t.translation.x);
    QVERIFY2(w.findChild<QLineEdit*>("command")->toolTip().contains("not in any file"),
             qPrintable(w.findChild<QLineEdit*>("command")->toolTip()));
    QString why;
    QVERIFY(!canvasMatchesItsCommandLine(w, why));  // the unedited file draws another picture

    // Cancel: nothing is copied.
    QApplication::clipboard()->setText("before");
    auto answer = [](const QString& button, QString* asked) {
      QTimer::singleShot(100, [button, asked] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) return;
        *asked = box->text();
        for (QAbstractButton* b : box->buttons())
          if (b->text() == button) b->click();
      });
    };
    QString asked;
    answer("Cancel", &asked);
    QVERIFY(!w.copyCommandLine());
    QVERIFY2(asked.contains("not in any file"), qPrintable(asked));
    QCOMPARE(QApplication::clipboard()->text(), QString("before"));

    // Save, then copy: the file dialog names the file, and the command names it too.
    QTemporaryDir dir;
    const QString saved = dir.filePath("edited.sc");
    answer("Save, then copy", &asked);
    // The file dialog, answered as a user names the file.
    w.setFilePicker([saved](const QString&, const QString&, bool save) { return save ? saved : QString(); });
    QVERIFY(w.copyCommandLine());
    QVERIFY(QFileInfo::exists(saved));
    const QString copied = QApplication::clipboard()->text();
    QVERIFY2(copied.contains(saved), qPrintable(copied));
    QVERIFY2(!w.findChild<QLineEdit*>("command")->toolTip().contains("not in any file"), "still marked");
    QVERIFY(waitIdle(w));
    QVERIFY2(canvasMatchesItsCommandLine(w, why), qPrintable(why));
  }

  // D4 of the viewer issue: Ctrl+Z with the focus in a hierarchy number field undoes the edit
  // (and Ctrl+Shift+Z redoes it); while a number is being typed it undoes the typing.
  void ctrlZInAHierarchyNumberFieldUndoesTheEdit() {
    MainWindow w(options());
    w.show();
    QApplication::setActiveWindow(&w);
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    w.selectNode(1);
    const double before = w.hierarchy().graph().nodes[1].transform.translation.y;
    auto* ty = w.findChild<QDoubleSpinBox*>("node-ty");
    ty->setFocus();
    ty->selectAll();
    QTest::keyClicks(ty, "1.25");
    QTest::keyClick(ty, Qt::Key_Return);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.hierarchy().graph().nodes[1].transform.translation.y, 1.25);
    QVERIFY(ty->hasFocus());
    QTest::keySequence(ty, QKeySequence::Undo);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.hierarchy().graph().nodes[1].transform.translation.y, before);
    QTest::keySequence(ty, QKeySequence::Redo);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.hierarchy().graph().nodes[1].transform.translation.y, 1.25);
    // Typing, not yet entered: the field's own undo, and the scene keeps its edit.
    ty->selectAll();
    QTest::keyClicks(ty, "7");
    QTest::keySequence(ty, QKeySequence::Undo);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.hierarchy().graph().nodes[1].transform.translation.y, 1.25);
  }

  // The mouse navigates as the sliders do: a left drag with the select tool turns the view
  // (0.4 degrees a pixel), a middle drag moves it, the wheel moves d1; the picture is what the
  // copied command line draws; a click without a drag still selects.
  void aDragTurnsTheViewTheMiddleButtonMovesItAndTheWheelMovesD1() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    Canvas* c = w.canvas("color");
    const zbuf::ViewParams v0 = w.state().view();
    drag(c, {100, 100}, {150, 120}, 10);
    QVERIFY(waitIdle(w));
    const zbuf::ViewParams v1 = w.state().view();
    QVERIFY2(std::abs(v1.ry - (v0.ry + 20)) < 0.5 && std::abs(v1.rx - (v0.rx + 8)) < 0.5,
             qPrintable(QString("rx %1 ry %2").arg(v1.rx).arg(v1.ry)));
    QCOMPARE(slider(w, "ry")->value(), v1.ry);  // the sliders show it
    QString why;
    QVERIFY2(canvasMatchesItsCommandLine(w, why), qPrintable(why));

    drag(c, {200, 150}, {230, 130}, 5, Qt::NoModifier, Qt::MiddleButton);
    QVERIFY(waitIdle(w));
    const zbuf::ViewParams v2 = w.state().view();
    QVERIFY(v2.tx > v1.tx && v2.ty > v1.ty);  // right and up on the canvas
    QCOMPARE(v2.rx, v1.rx);

    wheel(c, {200, 150}, 2);
    QVERIFY(waitIdle(w));
    QVERIFY(std::abs(w.state().view().d1 - v2.d1 * 0.81) < 1e-9 * v2.d1);
    wheel(c, {200, 150}, -1);
    QVERIFY(waitIdle(w));
    QVERIFY(std::abs(w.state().view().d1 - v2.d1 * 0.9) < 1e-9 * v2.d1);
    QVERIFY2(canvasMatchesItsCommandLine(w, why), qPrintable(why));

    // A click selects, and does not turn.
    const zbuf::ViewParams before = w.state().view();
    const auto at = pixelOfNode(w, 2);
    QVERIFY(at);
    QTest::mouseClick(c, Qt::LeftButton, Qt::NoModifier, *at);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.hierarchy().selected(), 2);
    QCOMPARE(w.state().view().rx, before.rx);

    // The trackball: a drag across the middle turns about the eye's y axis (and no other), a
    // circle around the rim about its z axis; both are the sliders' angles.
    w.findChild<QCheckBox*>("trackball")->setChecked(true);
    {
      const zbuf::ViewParams t0 = w.state().view();
      auto* area = w.findChild<QScrollArea*>("area-color");
      const QPointF middle = c->mapFrom(area->viewport(), area->viewport()->rect().center());
      drag(c, middle - QPointF(20, 0), middle + QPointF(20, 0), 4);
      QVERIFY(waitIdle(w));
      QVERIFY2(w.state().view().ry != t0.ry, "the trackball did not turn the view");
      QVERIFY2(canvasMatchesItsCommandLine(w, why), qPrintable(why));
      w.findChild<QCheckBox*>("trackball")->setChecked(false);
    }
    // With a tool that owns the left button, the right button turns.
    w.findChild<QComboBox*>("tool")->setCurrentText("move");
    QVERIFY(w.findChild<QLabel*>("navigationHint")->text().startsWith("Right drag"));
    drag(c, {100, 100}, {100, 150}, 5, Qt::NoModifier, Qt::RightButton);
    QVERIFY(waitIdle(w));
    // (A turn about the eye's x axis after ry = 20 moves all three angles, not rx alone.)
    const zbuf::ViewParams turned = w.state().view();
    QVERIFY2(std::abs(turned.rx - before.rx) > 5, qPrintable(QString("rx %1 -> %2").arg(before.rx).arg(turned.rx)));
    QVERIFY2(canvasMatchesItsCommandLine(w, why), qPrintable(why));
  }

  // Fit view (on load without a camera, and the F key after turning) puts every vertex inside
  // the view volume, for every bundled example and generator kind; a reload keeps the view.
  void fitViewPutsEveryVertexOfEveryExampleAndGeneratorInsideTheFrustum() {
    MainWindow w(options());
    w.show();
    QApplication::setActiveWindow(&w);
    const QStringList sources = {kExamples + "/table.sc", kExamples + "/arm.gltf", kExamples + "/teapot.bpt",
                                 "sphere:24x12", "grid:10x10", "random:300", "arm:", "teapot:4", "torus:1,0.3,24x12",
                                 "cone:1,2,16x4", "terrain:depth=4", "mountain:depth=4", "ellipsoid:3,1,0.2,16x8"};
    for (const QString& source : sources) {
      w.loadScene(source);
      QVERIFY(waitIdle(w));
      QVERIFY2(w.errorText().isEmpty(), qPrintable(source + ": " + w.errorText()));
      if (!w.state().camera()) QVERIFY2(verticesOutside(w) == 0, qPrintable(source + ": not fitted on load"));
      drag(w.canvas("color"), {50, 50}, {120, 90}, 6);
      wheel(w.canvas("color"), {50, 50}, -8);  // far out: the fit must bring it back
      QVERIFY(waitIdle(w));
      w.canvas("color")->setFocus();
      QTest::keyClick(&w, Qt::Key_F);
      QVERIFY(waitIdle(w));
      QVERIFY2(w.errorText().isEmpty(), qPrintable(source + ": " + w.errorText()));
      QVERIFY2(verticesOutside(w) == 0, qPrintable(source + QString(": %1 vertices outside").arg(verticesOutside(w))));
    }
    // The same file again keeps its view; another file without a camera is fitted.
    w.loadScene(kExamples + "/arm.gltf");
    QVERIFY(waitIdle(w));
    typeInto(w, "rx", "33");
    QVERIFY(waitIdle(w));
    w.loadScene(kExamples + "/arm.gltf");
    QVERIFY(waitIdle(w));
    QCOMPARE(w.state().view().rx, 33.0);
  }

  // The zoom: at 4x every picture pixel is a 4x4 block on every canvas, and the canvases
  // scroll together; fit puts the whole picture in its pane.
  void zoom4xShowsEachPixelAsA4x4BlockOnEveryCanvasAndTheyScrollTogether() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    w.findChild<QComboBox*>("zoom")->setCurrentText("4x");
    QCoreApplication::processEvents();
    for (const char* name : {"color", "depth"}) {
      Canvas* c = w.canvas(name);
      QCOMPARE(c->zoom(), 4.0);
      const QImage shown = c->grab().toImage().convertToFormat(QImage::Format_RGB888);
      const QImage picture = c->image().convertToFormat(QImage::Format_RGB888);
      QCOMPARE(shown.size(), picture.size() * 4);
      int wrong = 0;
      for (int y = 0; y < shown.height(); ++y)
        for (int x = 0; x < shown.width(); ++x) wrong += shown.pixel(x, y) != picture.pixel(x / 4, y / 4);
      QVERIFY2(wrong == 0, qPrintable(QString("%1: %2 screen pixels are not their block's").arg(name).arg(wrong)));
    }
    // A click at 4x names the picture's pixel under it.
    QTest::mouseClick(w.canvas("color"), Qt::LeftButton, Qt::NoModifier, QPoint(4 * 37 + 2, 4 * 21 + 3));
    QVERIFY2(w.pixelInfo().startsWith("Pixel (37, 278)"), qPrintable(w.pixelInfo()));
    auto* colour = w.findChild<QScrollArea*>("area-color");
    auto* depth = w.findChild<QScrollArea*>("area-depth");
    QVERIFY(colour && depth);
    colour->horizontalScrollBar()->setValue(123);
    colour->verticalScrollBar()->setValue(45);
    QCOMPARE(depth->horizontalScrollBar()->value(), 123);
    QCOMPARE(depth->verticalScrollBar()->value(), 45);
    w.findChild<QComboBox*>("zoom")->setCurrentText("fit");
    QCoreApplication::processEvents();
    const QSize shown = w.canvas("color")->size();
    QVERIFY(shown.width() <= colour->viewport()->width() && shown.height() <= colour->viewport()->height());
    // Ctrl+wheel steps the zoom.
    wheel(w.canvas("color"), {10, 10}, 1, Qt::ControlModifier);
    QCOMPARE(w.findChild<QComboBox*>("zoom")->currentText(), QString("1:1"));
  }

  // Next difference visits every pixel of the chosen class once, in raster order, marks and
  // centres it, then starts again. softpipe draws five of the table's pixels otherwise than
  // zbuf (edge pixels: within 2/256 pixel of an edge).
  void nextDifferenceStepsThroughAPlantedDifferenceOncePerPixelInRasterOrderAndAround() {
    // A 7 x 5 comparison with planted pixels: real errors (missing, wrong, depth) and two edges.
    std::vector<zbuf::PixelClass> classes(35, zbuf::PixelClass::Match);
    for (const std::size_t k : {3, 9, 20, 34}) classes[k] = zbuf::PixelClass::Missing;
    classes[12] = zbuf::PixelClass::Wrong;
    classes[27] = zbuf::PixelClass::Depth;
    classes[0] = classes[21] = zbuf::PixelClass::Edge;
    const QStringList choices = zbuf::viewer::differenceChoices();
    QCOMPARE(choices.front(), QString("real errors"));
    // The pixels visited from none marked until the walk comes around to the first, each
    // only while its rank is the next one.
    auto walk = [&](int choice) {
      std::vector<std::size_t> visited;
      std::optional<std::size_t> at;
      for (int i = 0; i < 10; ++i) {
        const auto step = zbuf::viewer::nextDifference(classes, choice, at);
        if (!step || step->rank != visited.size() + 1) break;
        visited.push_back(step->pixel);
        at = step->pixel;
      }
      return visited;
    };
    QCOMPARE(walk(0), (std::vector<std::size_t>{3, 9, 12, 20, 27, 34}));
    QCOMPARE(walk(int(choices.indexOf("edge"))), (std::vector<std::size_t>{0, 21}));
    QCOMPARE(walk(int(choices.indexOf("missing"))), (std::vector<std::size_t>{3, 9, 20, 34}));
    QVERIFY(!zbuf::viewer::nextDifference(classes, int(choices.indexOf("gap")), std::nullopt));
    // From the last, around to the first; the count is of the whole class.
    const auto around = zbuf::viewer::nextDifference(classes, 0, 34);
    QVERIFY(around);
    QCOMPARE(around->pixel, std::size_t(3));
    QCOMPARE(around->count, std::size_t(6));
  }

  void nextDifferenceVisitsEveryPixelOfTheChosenClassOnceAndCentresIt() {
#ifndef ZBUF_HAVE_REFERENCE
    QSKIP("built without OSMesa");
#else
    zbuf::viewer::ViewerOptions o = options();
    o.driver = "softpipe";
    MainWindow w(o);
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    w.setCompare(true);
    QVERIFY(waitIdle(w));
    QVERIFY(w.frame()->comparison);
    const std::vector<zbuf::PixelClass>& classes = w.frame()->comparison->comparison.classes;
    std::set<std::pair<int, int>> edges;
    const int width = w.frame()->result.width;
    for (std::size_t k = 0; k < classes.size(); ++k)
      if (classes[k] == zbuf::PixelClass::Edge) edges.insert({int(k % std::size_t(width)), int(k / std::size_t(width))});
    QVERIFY2(!edges.empty(), "softpipe and zbuf agree on every pixel: nothing to step through");
    QVERIFY(!w.nextDifference());  // no real errors
    w.findChild<QComboBox*>("differenceClass")->setCurrentText("edge");
    w.findChild<QComboBox*>("zoom")->setCurrentText("8x");
    std::set<std::pair<int, int>> visited;
    std::optional<QPoint> first;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      QTest::mouseClick(w.findChild<QPushButton*>("nextDifference"), Qt::LeftButton);
      const auto p = w.markedPixel();
      QVERIFY(p);
      if (!first) first = p;
      QVERIFY2(visited.insert({p->x(), p->y()}).second, "a pixel visited twice");
      QVERIFY(w.pixelInfo().contains("edge"));
      // Centred: the marked pixel's block is in the middle of the colour pane.
      auto* area = w.findChild<QScrollArea*>("area-color");
      const QPoint inPane = w.canvas("color")->mapTo(area->viewport(), QPoint(p->x() * 8 + 4, p->y() * 8 + 4));
      const QSize pane = area->viewport()->size();
      const bool edgeOfPicture = p->x() * 8 < pane.width() / 2 || p->y() * 8 < pane.height() / 2 ||
                                 (width - p->x()) * 8 < pane.width() / 2 || (w.frame()->result.height - p->y()) * 8 < pane.height() / 2;
      if (!edgeOfPicture)
        QVERIFY2(std::abs(inPane.x() - pane.width() / 2) <= 8 && std::abs(inPane.y() - pane.height() / 2) <= 8,
                 qPrintable(QString("(%1, %2) in a pane of %3x%4").arg(inPane.x()).arg(inPane.y()).arg(pane.width()).arg(pane.height())));
    }
    QVERIFY(visited == edges);
    QVERIFY(w.nextDifference());
    QCOMPARE(*w.markedPixel(), *first);  // around to the first
#endif
  }

  // At its minimum size the window shows every canvas and panel title uncut, and a message
  // (an error, the inspector's text) moves no canvas.
  void theWindowAtItsMinimumSizeCutsNothingAndAMessageMovesNoCanvas() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    w.setCompare(true);
    QVERIFY(waitIdle(w));
    w.resize(w.minimumSize());
    QCoreApplication::processEvents();
    QCOMPARE(w.size(), w.minimumSize());
    const QRect window = w.rect();
    for (const char* name : {"color", "depth", "gl", "mask"}) {
      auto* area = w.findChild<QScrollArea*>(QString("area-") + name);
      auto* title = w.findChild<QLabel*>(QString("title-") + name);
      QVERIFY(area && title);
      if (std::string(name) == "gl" || std::string(name) == "mask")
        if (!area->isVisible()) continue;  // built without OSMesa
      QVERIFY2(window.contains(inWindow(area)) && area->width() >= 150 && area->height() >= 100,
               qPrintable(QString("%1: %2x%3").arg(name).arg(area->width()).arg(area->height())));
      QVERIFY2(window.contains(inWindow(title)) && title->width() > 100, name);
    }
    auto* tabs = w.findChild<QTabWidget*>("tabs");
    QVERIFY(tabs && window.contains(inWindow(tabs)));
    for (int i = 0; i < tabs->count(); ++i)
      QVERIFY2(tabs->tabBar()->rect().contains(tabs->tabBar()->tabRect(i)) &&
                   tabs->tabBar()->tabRect(i).width() >= tabs->tabBar()->fontMetrics().horizontalAdvance(tabs->tabText(i)),
               qPrintable(tabs->tabText(i)));
    QVERIFY(window.contains(inWindow(w.findChild<QPushButton*>("redraw"))));

    std::map<QString, QRect> where;
    for (const char* name : {"color", "depth", "gl", "mask"}) where[name] = inWindow(w.findChild<QScrollArea*>(QString("area-") + name));
    w.loadScene(QString(ZBUF_SOURCE_DIR) + "/tests/data/composer/bad/truncated.sc");
    QVERIFY(waitIdle(w));
    QVERIFY(!w.errorText().isEmpty());
    w.inspectPixel(200, 150);
    QCoreApplication::processEvents();
    for (const auto& [name, rect] : where)
      QVERIFY2(inWindow(w.findChild<QScrollArea*>("area-" + name)) == rect, qPrintable(name + " moved"));
  }

  // Honest state: with auto-redraw a cheap change redraws at once; without it the picture is
  // marked out of date until Redraw; the inspector shows each new frame's values.
  void aCheapChangeRedrawsAStaleOneIsMarkedAndTheInspectorFollowsEachFrame() {
    zbuf::viewer::ViewerOptions o = options();
    o.redrawWhenCheap = true;
    MainWindow w(o);
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    const std::uint64_t before = w.frame()->serial;
    typeInto(w, "rx", "12");
    QVERIFY(waitIdle(w));
    QVERIFY(w.frame()->serial > before);
    QCOMPARE(w.frame()->request.view.rx, 12.0);
    QVERIFY(w.findChild<QLabel*>("stale")->text().isEmpty());

    w.findChild<QCheckBox*>("autoRedraw")->setChecked(false);
    const std::uint64_t shown = w.frame()->serial;
    typeInto(w, "rx", "20");
    QCoreApplication::processEvents();
    QCOMPARE(w.frame()->serial, shown);
    QVERIFY(w.findChild<QLabel*>("stale")->text().contains("Out of date"));

    w.inspectPixel(200, 150);
    const QString inspected = w.pixelInfo();
    w.findChild<QComboBox*>("colorMode")->setCurrentText("id");
    QTest::mouseClick(w.findChild<QPushButton*>("redraw"), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QVERIFY(w.findChild<QLabel*>("stale")->text().isEmpty());
    QVERIFY2(w.pixelInfo() != inspected && w.pixelInfo().startsWith("Pixel (200, "), qPrintable(w.pixelInfo()));
    QVERIFY(w.findChild<QLabel*>("time")->text().contains("from the request to the screen"));
  }

  // View > New from generator: every generator, its fields at their defaults, loads as the
  // spec the dialog shows; a bad field is the scene loader's error and the scene stays.
  void newFromGeneratorOffersEveryGeneratorWithItsParametersAndLoadsItsSpec() {
    MainWindow w(options());
    w.show();
    w.loadBoth(kScene, kCamera);
    QVERIFY(waitIdle(w));
    QString spec;
    QString field, value;
    auto answer = [&spec, &field, &value] {
      auto* poll = new QTimer;
      QObject::connect(poll, &QTimer::timeout, [poll, &spec, &field, &value] {
        for (QWidget* top : QApplication::topLevelWidgets())
          if (auto* d = qobject_cast<zbuf::viewer::GeneratorDialog*>(top); d && d->isVisible()) {
            if (!field.isEmpty()) d->findChild<QLineEdit*>("generator-" + field)->setText(value);
            spec = d->spec();
            poll->stop();
            poll->deleteLater();
            d->accept();
            return;
          }
      });
      poll->start(50);
    };
    for (const zbuf::viewer::GeneratorKind& kind : zbuf::viewer::generatorKinds()) {
      answer();
      QVERIFY(w.newFromGenerator(kind.name));
      QVERIFY(waitIdle(w));
      QVERIFY2(w.errorText().isEmpty(), qPrintable(kind.name + ": " + spec + ": " + w.errorText()));
      QCOMPARE(QString::fromStdString(w.state().scene()->source), spec);
      QVERIFY2(w.state().scene()->soup.size() > 0, qPrintable(spec));
      QVERIFY2(w.commandLine().contains(spec), qPrintable(w.commandLine()));
    }
    field = "slices", value = "two";
    answer();
    QVERIFY(w.newFromGenerator("torus"));
    QVERIFY(waitIdle(w));
    QVERIFY2(w.errorText().contains("torus"), qPrintable(w.errorText()));
    QCOMPARE(QString::fromStdString(w.state().scene()->source), QString("arm:turn=0,shoulder=30,elbow=-45,wrist=20,slices=16"));
  }

  // D3 of the viewer issue: every view option on zbuf-view's command line is in force, read
  // by the one table zbuf render reads (session/render_options.h), not copied over one by one.
  void everyViewOptionOnTheCommandLineDrawsTheCanvasZbufRenderDraws() {
    const QString scene = kScene, cam = kCamera, keys = kExamples + "/table-animation.json";
    const QList<QStringList> optionSets = {
        {scene, "--cam", cam, "--size", "160x120", "--d1", "6", "--d2", "5", "--fov", "35", "--rx", "10", "--ry",
         "20", "--rz", "5", "--tx", "0.1", "--ty", "-0.1", "--tz", "0.2"},
        {scene, "--cam", cam, "--size", "160x120", "--colors", "shaded", "--shading", "smooth", "--light", "1,0,0"},
        {scene, "--cam", cam, "--size", "160x120", "--colors", "material", "--depth-format", "f32", "--samples", "4"},
        {scene, "--cam", cam, "--size", "160x120", "--projection", "axonometric", "--axonometric", "dimetric:20,30"},
        {scene, "--cam", cam, "--size", "160x120", "--projection", "oblique", "--oblique", "cabinet", "--face", "zy"},
        {scene, "--cam", cam, "--size", "160x120", "--frustum", "clip", "--d1", "3", "--d2", "2"},
        {scene, "--cam", cam, "--size", "160x120", "--dof", "0.2,8", "--samples", "8"},
        {scene, "--cam", cam, "--size", "160x120", "--motion", "egg:move=0.5,0,0", "--motion", "cube:spin=30",
         "--samples", "4", "--shutter", "0.5"},
        {scene, "--cam", cam, "--size", "160x120", "--keys", keys, "--frame", "12"},
        // A scene without a camera opens fitted unless a slider option is given: --d1 is.
        {"sphere:10x6", "--d1", "5", "--size", "120x120", "--sphere-res", "12x7", "--binary-layout", "le64", "--max-triangles",
         "5000", "--max-file-mb", "4"},
        {"pattern:clip-space-planes", "--projection", "clip-space", "--size", "64x64", "--colors", "id"},
    };
    QTemporaryDir dir;
    for (const QStringList& options : optionSets) {
      const QString shot = dir.filePath("shot.png"), canvas = dir.filePath("canvas.png"), ours = dir.filePath("r.png");
      QFile::remove(canvas);
      QProcess view;
      view.start(ZBUF_VIEW_EXE, QStringList{"--screenshot", shot, "--save-image", canvas} + options);
      QVERIFY(view.waitForFinished(120000));
      const QString err = view.readAllStandardError();
      QVERIFY2(view.exitCode() == 0, qPrintable(options.join(' ') + ": " + err));
      QProcess render;
      render.start(ZBUF_EXE, QStringList{"render"} + options + QStringList{"-o", ours, "-q"});
      QVERIFY(render.waitForFinished(120000));
      QVERIFY2(render.exitCode() == 0, qPrintable(options.join(' ') + ": " + render.readAllStandardError()));
      const QImage a = QImage(canvas).convertToFormat(QImage::Format_RGB888);
      const QImage b = QImage(ours).convertToFormat(QImage::Format_RGB888);
      QVERIFY2(!a.isNull() && a.size() == b.size(), qPrintable(options.join(' ')));
      int differ = 0;
      for (int y = 0; y < a.height(); ++y) differ += std::memcmp(a.constScanLine(y), b.constScanLine(y), 3 * a.width()) != 0;
      QVERIFY2(differ == 0, qPrintable(QString("%1: %2 rows differ from zbuf render's").arg(options.join(' ')).arg(differ)));
    }
  }

  void badViewOptionsExitWithStatusTwoAndTheirMessage() {
    const QList<QPair<QStringList, QString>> bad = {
        {{"--colors", "blue"}, "--colors: expected random, id, material or shaded, found 'blue'"},
        {{"--projection", "fisheye"}, "clip-space"},
        {{"--d1", "far"}, "--d1: expected a number, found 'far'"},
        {{"--motion", "*:move=1,0,0", "--keys", "k.json"}, "--motion and --keys: give one or the other"},
        {{"--no-such-option"}, "--no-such-option"},
    };
    for (const auto& [args, message] : bad) {
      QProcess p;
      p.start(ZBUF_VIEW_EXE, args + QStringList{"--screenshot", "never.png"});
      QVERIFY(p.waitForFinished(60000));
      const QString err = p.readAllStandardError();
      QVERIFY2(p.exitCode() == 2, qPrintable(args.join(' ') + QString(": exit %1: ").arg(p.exitCode()) + err));
      QVERIFY2(err.contains(message), qPrintable(args.join(' ') + ": " + err));
    }
  }

  void screenshotWritesTheWholeWindowAndABadFileExitsWithItsMessage() {
    QTemporaryDir dir;
    const QString shot = dir.filePath("shot.png");
    QProcess p;
    p.start(ZBUF_VIEW_EXE, {"--screenshot", shot, "--size", "200x150", "--rx", "30", "--samples", "3"});
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitCode(), 0);
    // The view options of the command line are in force: they are in the window's command.
    const QString out = p.readAllStandardOutput();
    QVERIFY2(out.contains("--size 200x150 ") && out.contains("--rx 30 ") && out.contains("--samples 3") &&
                 out.contains("Redraw: "), qPrintable(out));
    const QImage image(shot);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() > 400 && image.height() > 300);  // the window, not only a canvas

    const QString bad = QString(ZBUF_SOURCE_DIR) + "/tests/data/composer/bad/truncated.sc";
    p.start(ZBUF_VIEW_EXE, {bad, "--screenshot", dir.filePath("bad.png")});
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitCode(), 2);
    QVERIFY2(QString(p.readAllStandardError()).contains("truncated.sc"), "no file name in the message");
    QVERIFY(!QFileInfo::exists(dir.filePath("bad.png")));

    p.start(ZBUF_VIEW_EXE, {"--d2", "-1", "--screenshot", dir.filePath("x.png")});
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitCode(), 2);
  }
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);  // settings in a test location, not the user's
  QApplication app(argc, argv);
  // Settings of this process's own: CTest runs the test functions as parallel processes, and
  // one's init() clearing shared settings raced another's check of its recent files.
  QTemporaryDir settingsDir;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
  QApplication::setOrganizationName("zbuf-test");
  QApplication::setApplicationName("zbuf-view-test");
  TestViewer test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_viewer.moc"
