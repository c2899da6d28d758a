// The viewer's window. See main_window.h.
#include "viewer/main_window.h"
#include "viewer/generator_dialog.h"
#include "viewer/steady_label.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <fstream>

#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <glm/geometric.hpp>

#include "renderer/animation/keyframes.h"
#include "renderer/scene/gltf_hierarchy.h"
#include "renderer/io/image_io.h"
#include "renderer/scene/composer.h"
#include "renderer/session/navigation.h"
#include "renderer/view/sample_offsets.h"
#include "harness/compare.h"
#include "harness/suite.h"

namespace zbuf::viewer {
namespace {

constexpr int kRecentMax = 8;
// Nothing is cut off down to this size (tests/viewer: theWindowAtItsMinimumSize...).
constexpr int kMinimumWidth = 960, kMinimumHeight = 600;
constexpr int kMedianOf = 10;
constexpr double kCheapRedrawMs = 50;  // auto-redraw redraws on every change below this
// The zoom box's scales, in its order (0: fit the pane).
constexpr double kZoomScales[] = {0, 1, 2, 4, 8};

QString q(const std::string& s) { return QString::fromStdString(s); }


}  // namespace

MainWindow::MainWindow(ViewerOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)), worker_(std::make_unique<RenderWorker>()) {
  setObjectName("zbuf-view");
  setWindowTitle("zbuf-view");
  setAcceptDrops(true);
  buildUi();
  buildMenus();
  connect(worker_.get(), &RenderWorker::frameReady, this, &MainWindow::onFrame, Qt::QueuedConnection);
  // A long redraw says how far it is: each sample pass as it is done.
  connect(worker_.get(), &RenderWorker::passDone, this, [this](std::uint64_t serial, int done, int total) {
    if (serial != wantedSerial_ || (shown_ && shown_->serial == serial)) return;
    time_->setText(QString("rendering: %1 of %2 sample passes done, %3 ms so far%4")
                       .arg(done)
                       .arg(total)
                       .arg(double(requested_.nsecsElapsed()) / 1e6, 0, 'f', 0)
                       .arg(render_->compare() ? "; then OpenGL's passes and the comparison" : ""));
  }, Qt::QueuedConnection);
  for (int i = 0; i < 2; ++i) {
    editViews_[std::size_t(i)].worker = std::make_unique<RenderWorker>();
    connect(editViews_[std::size_t(i)].worker.get(), &RenderWorker::frameReady, this,
            [this, i](std::shared_ptr<const Frame> frame) { onEditFrame(i + 1, std::move(frame)); }, Qt::QueuedConnection);
  }
  loader_ = new SceneLoader(this);
  connect(loader_, &SceneLoader::finished, this, &MainWindow::finishLoad);
  connect(loader_, &SceneLoader::progress, this, [this](double fraction, const QString& stage) {
    progress_->setRange(0, 100);
    progress_->setValue(int(fraction * 100));
    progress_->setFormat(stage + " %p%");
  });
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  if (auto* splitter = findChild<QSplitter*>("splitter")) splitter->restoreState(settings.value("window/splitter").toByteArray());
  rebuildRecentMenu();
  syncWidgets(true);
  updateNavigationHint();
}

void MainWindow::updateNavigationHint() {
  const Tool tool = hierarchy_->tool();
  const std::string_view name = kToolNames.name(tool);
  const QString left = tool == Tool::Select
                           ? QString("Left drag: turn the view (a click selects)")
                           : "Right drag: turn the view (the left button is the " +
                                 QString::fromUtf8(name.data(), qsizetype(name.size())) + " tool's)";
  navigationHint_->setText(left + " - middle drag: move it - wheel: d1 - F: fit view - Ctrl+wheel: zoom the canvases");
}

MainWindow::~MainWindow() {
  delete loader_;  // waits for a load in progress, before the state it would be given goes
  loader_ = nullptr;
  worker_.reset();  // joins the render thread before the widgets go
  for (EditViewSlot& slot : editViews_) slot.worker.reset();
}

Canvas* MainWindow::canvas(const QString& name) const {
  return grid_->canvas(name);
}

// The worker may still be returning to its queue after sending the frame; the frame on the
// canvases is what counts.
bool MainWindow::idle() const {
  if (loader_->busy() || wantedSerial_ != (shown_ ? shown_->serial : 0)) return false;
  for (const EditViewSlot& slot : editViews_)
    if (edit_->viewsShown() && slot.wanted != (slot.shown ? slot.shown->serial : 0)) return false;
  return true;
}

void MainWindow::buildUi() {
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->setObjectName("splitter");
  setCentralWidget(splitter);

  // The control panel: what the scene is, Redraw and its time, then the panels in tabs.
  auto* panelArea = new QWidget(splitter);
  panelArea->setObjectName("panel");
  auto* column = new QVBoxLayout(panelArea);
  column->setContentsMargins(4, 4, 4, 0);
  sceneLabel_ = new QLabel(panelArea);
  sceneLabel_->setObjectName("scene");
  // One line (a long path would push the tabs down); the whole text is the tooltip.
  sceneLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  column->addWidget(sceneLabel_);
  // In the status bar: one line that never moves the layout; the whole text is its tooltip.
  error_ = new QLabel(panelArea);
  error_->setObjectName("error");
  error_->setStyleSheet("color: #b00000; font-weight: bold");
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_->setWordWrap(false);
  error_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  statusBar()->addWidget(error_, 1);
  auto* staleBox = new SteadyLabel("stale", false, this);  // cleared at every redraw
  stale_ = staleBox->label();
  stale_->setStyleSheet("color: #8a5a00; font-weight: bold");
  statusBar()->addPermanentWidget(staleBox);
  progress_ = new QProgressBar(this);
  progress_->setObjectName("progress");
  progress_->setVisible(false);
  progress_->setMaximumWidth(260);
  statusBar()->addPermanentWidget(progress_);
  auto* redrawButton = new QPushButton("Redraw", panelArea);
  redrawButton->setObjectName("redraw");
  redrawButton->setToolTip("Render the whole job now (F5 or Ctrl+R)");
  redrawButton->setMinimumHeight(32);
  connect(redrawButton, &QPushButton::clicked, this, &MainWindow::redraw);
  column->addWidget(redrawButton);
  auto* timeBox = new SteadyLabel("time", true, panelArea);  // set as a redraw starts and ends
  time_ = timeBox->label();
  time_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  column->addWidget(timeBox);
  buildPanels(column);

  auto* right = new QWidget(splitter);
  buildCanvases(right);
  splitter->addWidget(panelArea);
  splitter->addWidget(right);
  splitter->setStretchFactor(1, 1);
  panelArea->setMinimumWidth(440);
  // The panel's sliders, boxes and spin boxes turn with the wheel only when they have the
  // focus; otherwise the wheel scrolls the tab.
  for (QWidget* w : panelArea->findChildren<QWidget*>())
    if (qobject_cast<QAbstractSlider*>(w) || qobject_cast<QComboBox*>(w) || qobject_cast<QAbstractSpinBox*>(w)) {
      w->setFocusPolicy(Qt::StrongFocus);
      w->installEventFilter(this);
    }
  addShortcut("fitView", "Fit view", QKeySequence("F"), [this] { fitView(); });
  addShortcut("nextDifference", "Next difference", QKeySequence("F6"), [this] { nextDifference(); });
  setMinimumSize(kMinimumWidth, kMinimumHeight);
  resize(1280, 720);
  // The zoom asked for at start, if the box has it; else fit.
  const auto* start = std::find(std::begin(kZoomScales), std::end(kZoomScales), options_.zoom);
  bar_->setZoomIndex(start == std::end(kZoomScales) ? 0 : int(start - std::begin(kZoomScales)));
  grid_->setZoom(start == std::end(kZoomScales) ? 0 : *start);
}

template <class Panel>
void MainWindow::connectPanel(Panel* panel) {
  connect(panel, &Panel::edited, this, &MainWindow::panelEdited);
  connect(panel, &Panel::refused, this, &MainWindow::panelRefused);
  connect(panel, &Panel::notANumber, this, &MainWindow::showError);
}

void MainWindow::panelEdited() {
  showError({});
  syncWidgets(false);
  changed();
}

void MainWindow::panelRefused(const QString& why) {
  showError(why);
  syncWidgets(false);
}

void MainWindow::buildPanels(QVBoxLayout* column) {
  auto* tabs = new QTabWidget(column->parentWidget());
  tabs->setObjectName("tabs");
  // Each tab scrolls on its own when the window is short.
  auto addTab = [&](const QString& name, const QString& title, QWidget* content) {
    auto* area = new QScrollArea(tabs);
    area->setObjectName("tab-" + name);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    auto* page = new QWidget(area);
    area->setWidget(page);
    auto* layout = new QVBoxLayout(page);
    content->setParent(page);
    layout->addWidget(content);
    layout->addStretch(1);
    tabs->addTab(area, title);
  };

  view_ = new ViewPanel(state_);
  connectPanel(view_);
  connect(view_, &ViewPanel::fitRequested, this, [this] { fitView(); });
  addTab("view", "View", view_);

  render_ = new RenderPanel(state_, options_.autoRedraw || options_.redrawWhenCheap, options_.progressive,
                            q(options_.driver));
  connectPanel(render_);
  render_->setPaneSize([this] { return grid_->paneSize(); });
  connect(render_, &RenderPanel::compareToggled, this, [this](bool) { redraw(); });
  connect(render_, &RenderPanel::driverChosen, this, [this](const QString& t) {
    if (t.toStdString() == options_.driver) return;
    if (referenceUsed_) {
      showError("OSMesa chooses its driver once per process: restart zbuf-view with --driver " + t);
      render_->showDriver(q(options_.driver));
      return;
    }
    options_.driver = t.toStdString();
  });
  addTab("render", "Render", render_);
  auto* redrawAction = new QAction("Redraw", this);
  redrawAction->setObjectName("action-redraw");
  redrawAction->setShortcuts({QKeySequence("F5"), QKeySequence("Ctrl+R")});
  connect(redrawAction, &QAction::triggered, this, &MainWindow::redraw);
  addAction(redrawAction);
  auto* compareAction = new QAction("Compare with OpenGL", this);
  compareAction->setShortcut(QKeySequence("Ctrl+G"));
  connect(compareAction, &QAction::triggered, render_, &RenderPanel::toggleCompare);
  addAction(compareAction);

  timeline_ = new TimelinePanel(state_);
  connectPanel(timeline_);
  connect(timeline_, &TimelinePanel::stepRequested, this, &MainWindow::stepFrame);
  connect(timeline_, &TimelinePanel::playToggled, this, &MainWindow::setPlaying);
  connect(timeline_, &TimelinePanel::clearRequested, this, &MainWindow::clearKeys);
  connect(timeline_, &TimelinePanel::frameChosen, this, [this](int f) { setFrame(f); });
  connect(&playTimer_, &QTimer::timeout, this, &MainWindow::playTick);
  for (const auto& [name, key, fn] : std::vector<std::tuple<QString, QKeySequence, std::function<void()>>>{
           {"prevFrame", QKeySequence("Ctrl+Left"), [this] { stepFrame(-1); }},
           {"nextFrame", QKeySequence("Ctrl+Right"), [this] { stepFrame(1); }},
           {"play", QKeySequence("Ctrl+P"), [this] { timeline_->togglePlay(); }}})
    addShortcut(name, name, key, fn);
  addTab("animation", "Animation", timeline_);

  hierarchy_ = new HierarchyPanel;
  connect(hierarchy_, &HierarchyPanel::nodeSelected, this, &MainWindow::selectNode);
  connect(hierarchy_, &HierarchyPanel::transformEdited, this, [this](int node, NodeTransform t) {
    if (editor_.setTransform(node, t)) hierarchyEdited();
  });
  connect(hierarchy_, &HierarchyPanel::undoRequested, this, &MainWindow::undoEdit);
  connect(hierarchy_, &HierarchyPanel::redoRequested, this, &MainWindow::redoEdit);
  connect(hierarchy_, &HierarchyPanel::toolChanged, this, &MainWindow::toolChanged);
  connect(hierarchy_, &HierarchyPanel::saveRequested, this, [this] {
    const QString p = pickFile("Save hierarchy (glTF 2.0)", "glTF (*.gltf *.glb)", true);
    if (!p.isEmpty()) saveHierarchy(p);
  });
  addShortcut("undo", "Undo edit", QKeySequence::Undo, [this] { undoEdit(); });
  addShortcut("redo", "Redo edit", QKeySequence::Redo, [this] { redoEdit(); });
  addTab("hierarchy", "Hierarchy", hierarchy_);

  edit_ = new EditPanel;
  connect(edit_, &EditPanel::viewsChanged, this, [this] {
    setupEditViews(true);
    redraw();
  });
  connect(edit_, &EditPanel::brushChanged, this, &MainWindow::showBrush);
  connect(edit_, &EditPanel::saveRequested, this, &MainWindow::saveSceneAs);
  addTab("editing", "Editing", edit_);

  const QString scenes = "Scenes (*.sc *.scb *.bpt *.obj *.ply *.stl *.off *.gltf *.glb *.dae *.3ds);;All files (*)";
  const QString cameras = "Cameras (*.cam);;All files (*)";
  auto ask = [this](const QString& title, const QString& filter, bool save, std::function<void(const QString&)> then) {
    return [this, title, filter, save, then] {
      const QString p = pickFile(title, filter, save);
      if (!p.isEmpty()) then(p);
    };
  };
  auto pickBoth = [this, scenes, cameras] {
    const QString s = pickFile("Load both: the scene", scenes, false);
    if (s.isEmpty()) return;
    const QString c = pickFile("Load both: the camera", cameras, false);
    if (!c.isEmpty()) loadBoth(s, c);
  };
  const std::vector<std::tuple<QString, QString, QKeySequence, std::function<void()>>> fileActions = {
      {"loadScene", "Load scene", QKeySequence("Ctrl+O"), ask("Load scene", scenes, false, [this](const QString& p) { loadScene(p); })},
      {"loadCamera", "Load camera", QKeySequence("Ctrl+Shift+O"), ask("Load camera", cameras, false, [this](const QString& p) { loadCamera(p); })},
      {"loadBoth", "Load both", QKeySequence("Ctrl+B"), pickBoth},
      {"loadKeys", "Load keyframes", QKeySequence("Ctrl+K"),
       ask("Load keyframes", "Keyframe files (*.json);;All files (*)", false, [this](const QString& p) { loadKeys(p); })},
      {"resetView", "Reset view", QKeySequence("Ctrl+0"), [this] { resetView(); }},
      {"saveImage", "Save image", QKeySequence("Ctrl+S"),
       ask("Save image", "Images (*.png *.tif *.exr *.jpg);;All files (*)", true, [this](const QString& p) { saveImage(p); })},
      {"saveDepth", "Save depth", QKeySequence("Ctrl+D"),
       ask("Save depth (EXR/TIFF: float window z; PNG: the visualization)", "Depth (*.exr *.tif *.png);;All files (*)", true,
           [this](const QString& p) { saveDepth(p); })},
      {"saveCamera", "Save camera", QKeySequence("Ctrl+Shift+S"),
       ask("Save camera", "Cameras (*.cam)", true, [this](const QString& p) { saveCamera(p); })},
      {"copyCommand", "Copy command line", QKeySequence("Ctrl+Shift+C"), [this] { copyCommandLine(); }},
      {"addToSuite", "Add to suite", QKeySequence("Ctrl+Shift+A"),
       ask("Add to suite: the case file (SUITE/FAMILY/NAME.json)", "Conformance cases (*.json)", true,
           [this](const QString& p) { addToSuite(p); })},
  };
  std::vector<QAction*> actions;
  for (const auto& [name, text, key, fn] : fileActions) actions.push_back(addShortcut(name, text, key, fn));
  files_ = new FilesPanel(actions);
  addTab("files", "Files", files_);
  column->addWidget(tabs, 1);
}

void MainWindow::buildCanvases(QWidget* right) {
  auto* rightColumn = new QVBoxLayout(right);
  rightColumn->setContentsMargins(0, 0, 0, 0);
  // Above the canvases: the zoom they share, the magnifier, the differences, the mouse's keys.
  bar_ = new CanvasBar(differenceChoices(), right);
  rightColumn->addWidget(bar_);
  connect(bar_, &CanvasBar::zoomChosen, this,
          [this](int i) { setCanvasZoom(kZoomScales[std::size_t(std::clamp(i, 0, int(std::size(kZoomScales)) - 1))]); });
  connect(bar_, &CanvasBar::nextDifferenceRequested, this, [this] { nextDifference(); });
  connect(bar_, &CanvasBar::differenceClassChanged, this, [this] { grid_->mark(std::nullopt); });
  navigation_ = new NavigationController(state_, this);
  navigation_->setLeftButtonNavigates([this] { return hierarchy_->tool() == Tool::Select; });
  connect(bar_, &CanvasBar::trackballToggled, navigation_, &NavigationController::setTrackball);
  connect(navigation_, &NavigationController::navigated, this, &MainWindow::navigate);
  connect(navigation_, &NavigationController::clicked, this, &MainWindow::pickNode);
  connect(navigation_, &NavigationController::zoomStepped, bar_, &CanvasBar::stepZoom);
  navigationHint_ = new QLabel(right);
  navigationHint_->setObjectName("navigationHint");
  navigationHint_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  navigationHint_->setStyleSheet("color: palette(mid)");
  rightColumn->addWidget(navigationHint_);
  grid_ = new CanvasGrid(right);
  rightColumn->addWidget(grid_, 1);
  connect(grid_, &CanvasGrid::zoomApplied, bar_, &CanvasBar::showZoomScale);
  connect(bar_, &CanvasBar::magnifierToggled, grid_, &CanvasGrid::setMagnifier);
  inspector_ = new InspectorPanel(right);
  rightColumn->addWidget(inspector_);
  // The canvases of the frame: the pixel under the mouse is reported, and the mouse navigates.
  for (const char* name : {"color", "depth", "gl", "mask"}) {
    Canvas* c = grid_->canvas(name);
    connect(c, &Canvas::hovered, this, &MainWindow::showPixel);
    connect(c, &Canvas::clicked, this, &MainWindow::showPixel);
    navigation_->attach(c, grid_->area(name));
  }
  {
    Canvas* c = grid_->canvas("color");
    connect(c, &Canvas::pressed, this, &MainWindow::canvasPressed);
    connect(c, &Canvas::dragged, this, &MainWindow::canvasDragged);
    connect(c, &Canvas::released, this, [this] { canvasReleased(); });
    // The select tool selects on a click that does not turn the view (the navigation's); the
    // widget tools select where a press misses the widget.
    connect(c, &Canvas::clicked, this, [this](int x, int y) {
      if (hierarchy_->tool() != Tool::Select) pickNode(x, y);
    });
    // Keys on the canvas keep a trackball drag to an axis (X, Y, Z) or free it (N).
    connect(c, &Canvas::keyPressed, this, [this](int key) {
      if (key == Qt::Key_X) hierarchy_->setConstraint(0);
      if (key == Qt::Key_Y) hierarchy_->setConstraint(1);
      if (key == Qt::Key_Z) hierarchy_->setConstraint(2);
      if (key == Qt::Key_N) hierarchy_->setConstraint(-1);
    });
  }
  // The edit views: their own frames, no pixel report (that names the colour canvas's frame).
  for (int i = 0; i < 2; ++i) {
    Canvas* c = grid_->canvas(QString("edit%1").arg(i + 1));
    connect(c, &Canvas::pressed, this, [this, i](QPointF p, Qt::KeyboardModifiers m) { editPressed(i + 1, p, m); });
    connect(c, &Canvas::dragged, this, [this, i](QPointF p, Qt::KeyboardModifiers) { editDragged(i + 1, p); });
    connect(c, &Canvas::released, this, [this] { editReleased(); });
  }
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Wheel) {  // a panel's slider, box or spin box
    auto* w = qobject_cast<QWidget*>(watched);
    if (w && !w->hasFocus()) {
      event->ignore();  // not handled here: it goes on to the scrolling pane
      return true;
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

QAction* MainWindow::addShortcut(const QString& name, const QString& text, const QKeySequence& key,
                                 std::function<void()> fn) {
  auto* action = new QAction(text, this);
  action->setObjectName("action-" + name);
  action->setShortcut(key);
  connect(action, &QAction::triggered, this, std::move(fn));
  addAction(action);
  return action;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  QMenu* view = menuBar()->addMenu("&View");
  for (QAction* a : actions()) {
    const QString n = a->objectName();
    (n.startsWith("action-load") || n.startsWith("action-save") || n == "action-copyCommand" || n == "action-addToSuite" ? file : view)->addAction(a);
  }
  QAction* generate = view->addAction("New from generator...", this, [this] { newFromGenerator(); });
  generate->setObjectName("action-newFromGenerator");
  generate->setShortcut(QKeySequence("Ctrl+N"));
  recentMenu_ = file->addMenu("Recent files");
  file->addSeparator();
  QAction* quit = file->addAction("Quit", QKeySequence::Quit, this, &QWidget::close);
  quit->setObjectName("action-quit");
}

QString MainWindow::pickFile(const QString& title, const QString& filter, bool save) {
  if (filePicker_) return filePicker_(title, filter, save);
  QSettings settings;
  const QString folder = settings.value("lastFolder").toString();
  const QString path = save ? QFileDialog::getSaveFileName(this, title, folder, filter)
                            : QFileDialog::getOpenFileName(this, title, folder, filter);
  if (!path.isEmpty()) settings.setValue("lastFolder", QFileInfo(path).absolutePath());
  return path;
}

void MainWindow::loadScene(const QString& path) { startLoad(path, {}); }

bool MainWindow::newFromGenerator(const QString& kind) {
  GeneratorDialog dialog(this);
  if (!kind.isEmpty()) dialog.choose(kind);
  if (dialog.exec() != QDialog::Accepted) return false;
  loadScene(dialog.spec());  // a bad parameter is reported as any scene's error, the scene stays
  return true;
}
void MainWindow::loadCamera(const QString& path) { startLoad({}, path); }
void MainWindow::loadBoth(const QString& scenePath, const QString& cameraPath) { startLoad(scenePath, cameraPath); }

void MainWindow::startLoad(const QString& scenePath, const QString& cameraPath) {
  progress_->setVisible(true);
  progress_->setRange(0, 0);
  progress_->setFormat("loading");
  loader_->start(scenePath, cameraPath, options_.loadSettings);
}

void MainWindow::finishLoad(const LoadedFiles& r) {
  loadMs_ = r.ms;
  progress_->setVisible(false);
  if (!r.error.isEmpty()) {
    showError("Not loaded: " + r.error + " (the scene, camera and sliders are as they were)");
    emit loadFinished(false);
    return;
  }
  if (r.camera) state_.setCameraFile(r.cameraPath.toStdString(), *r.camera);
  // The same file again (edited elsewhere, say) keeps the view it is seen in.
  const bool reload = r.scene && !r.camera && state_.scene() && !state_.scene()->source.empty() &&
                      state_.scene()->source == r.scene->source;
  const ViewParams before = state_.view();
  QString keysDropped;
  if (r.scene) {
    try {
      state_.setScene(r.scene);
    } catch (const AnimationError& e) {
      // The keyframes name what this scene does not have: the scene wins, the keys go.
      keysDropped = "The keyframes do not fit this scene and were put aside: " + q(e.what());
      setPlaying(false);
      state_.setAnimation(nullptr, {});
      keysFile_.clear();
      state_.setScene(r.scene);
    }
  }
  if (reload) {
    try {
      state_.setView(before);
    } catch (const ViewError&) {
      // The view does not suit the file as it is now: it keeps the one loading gave.
    }
  } else if (r.scene && !state_.camera()) {
    // No camera to look through: the whole scene in view, not the default view's guess.
    if (const auto fitted = zbuf::fitView(state_.view(), state_.camera(), state_.scene()->soup.bounds)) {
      try {
        state_.setView(*fitted);
      } catch (const ViewError&) {
      }
    }
  }
  if (r.scene) setupHierarchy();
  if (r.scene) setupEditViews(true);
  if (!r.scenePath.isEmpty()) addRecent(r.scenePath);
  if (!r.cameraPath.isEmpty()) addRecent(r.cameraPath);
  showError(keysDropped);
  syncWidgets(true);
  redraw();
  emit loadFinished(true);
}

void MainWindow::syncWidgets(bool recentre) {
  // The lens's focus starts at the frustum centre (a lens of radius 0 until the aperture moves).
  if (recentre && !state_.depthOfField().enabled()) state_.setDepthOfField({0, state_.view().d1});
  view_->showState(recentre);
  render_->showState(recentre);
  timeline_->showState(recentre, timelineRange());
  updateFrameLabel();
  const LoadedScene& scene = *state_.scene();
  QString text = "Scene: " + (scene.source.empty() ? QString("(none)") : q(scene.source)) + " - " +
                 QString::number(scene.soup.input) + " triangles";
  text += state_.cameraFile().empty() ? (state_.camera() ? QString(", its own camera") : QString(", no camera"))
                                      : ", camera " + q(state_.cameraFile());
  sceneLabel_->setText(text);
  sceneLabel_->setToolTip(text);
  showCommandLine();
}

bool MainWindow::loadKeys(const QString& path) {
  try {
    auto animation = std::make_shared<const Animation>(readKeyframeFile(path.toStdString()));
    if (!setAnimation(animation, {"--keys", path.toStdString()})) return false;
    keysFile_ = path;
    addRecent(path);
    const auto [first, last] = timelineRange();
    setFrame(first);
    return true;
  } catch (const AnimationError& e) {
    showError("Keyframes not loaded: " + q(e.what()) + " (the animation is as it was)");
    return false;
  }
}

bool MainWindow::setAnimation(std::shared_ptr<const Animation> animation, std::vector<std::string> arguments) {
  try {
    state_.setAnimation(std::move(animation), std::move(arguments));
  } catch (const AnimationError& e) {
    showError("Keyframes not loaded: " + q(e.what()) + " (the animation is as it was)");
    return false;
  } catch (const ViewError& e) {
    showError("Keyframes not loaded: " + q(e.what()) + " (the animation is as it was)");
    return false;
  }
  keysFile_.clear();
  showError({});
  syncWidgets(false);
  changed();
  return true;
}

void MainWindow::clearKeys() {
  setPlaying(false);
  state_.setAnimation(nullptr, {});
  keysFile_.clear();
  syncWidgets(false);
  changed();
}

std::pair<int, int> MainWindow::timelineRange() const {
  const auto& a = state_.animation();
  if (!a) return {0, 0};
  if (a->frames) return *a->frames;
  const auto [lo, hi] = a->keyedRange();
  return {int(std::floor(lo)), std::max(int(std::floor(lo)) + 1, int(std::ceil(hi)))};
}

void MainWindow::updateFrameLabel() {
  if (!state_.animation()) {
    timeline_->showFrameText("Nothing moves: load keyframes (Ctrl+K), or start with --motion");
    return;
  }
  const auto [first, last] = timelineRange();
  QString text = QString("frame %1 of %2..%3").arg(state_.frame()).arg(first).arg(last);
  if (!keysFile_.isEmpty()) text += " - " + QFileInfo(keysFile_).fileName();
  if (shown_ && shown_->final && shown_->request.frame == state_.frame())
    text += QString(" - %1 ms to draw").arg(shown_->redrawMs, 0, 'f', 1);
  if (playing()) text += QString(" - playing at up to %1 frames/s").arg(state_.animation()->fps);
  timeline_->showFrameText(text);
}

void MainWindow::setFrame(double frame) {
  if (!state_.animation()) return;
  try {
    state_.setFrame(frame);
    showError({});
  } catch (const ViewError& e) {
    // A keyed slider that reaches an impossible view (d2 past 2 d1, say) at this frame.
    showError("frame " + QString::number(frame) + ": " + q(e.what()) + " - the frame is as it was");
  }
  syncWidgets(false);
  if (playing()) return;  // the player redraws when the last frame is shown
  redraw();
}

void MainWindow::stepFrame(int delta) {
  if (!state_.animation()) return;
  const auto [first, last] = timelineRange();
  int next = int(std::lround(state_.frame())) + delta;
  if (next > last) next = first;  // around, as a player loops
  if (next < first) next = last;
  setFrame(next);
}

void MainWindow::setPlaying(bool on) {
  if (on && !state_.animation()) on = false;
  timeline_->showPlaying(on);
  if (on) {
    playTimer_.start(int(std::lround(1000.0 / state_.animation()->fps)));
  } else {
    playTimer_.stop();
  }
  syncWidgets(false);
}

void MainWindow::playTick() {
  // A frame is drawn whole before the next is asked for: slow frames slow the player down
  // rather than piling up requests.
  if (!idle()) return;
  stepFrame(1);
  redraw();
}

void MainWindow::applyView(const ViewParams& view) {
  try {
    state_.setView(view);
  } catch (const ViewError& e) {
    showError(q(e.what()));
  }
  syncWidgets(false);
}

bool MainWindow::applyOptions(const RenderOptions& options) {
  bool ok = true;
  try {
    options.applyTo(state_);
    keysFile_.clear();
    showError({});
  } catch (const std::exception& e) {
    showError("Options not applied: " + q(e.what()));
    ok = false;
  }
  syncWidgets(false);
  changed();
  return ok;
}

void MainWindow::setProjection(const ProjectionParams& projection) {
  try {
    state_.setProjection(projection);
    showError({});
  } catch (const ViewError& e) {
    showError(q(e.what()) + " - the view is as it was");
  }
  syncWidgets(false);
  changed();
}

void MainWindow::setCompare(bool on) { render_->setCompare(on); }

void MainWindow::changed() {
  showCommandLine();
  // What the last whole frame cost the worker: the redraw, the triangle ids and OpenGL.
  const double lastMs = shown_ && shown_->final ? shown_->redrawMs + shown_->idsMs + shown_->openglMs : 0;
  if (render_->autoRedraw() && (lastMs < kCheapRedrawMs || options_.autoRedraw)) {
    redraw();
    return;
  }
  stale_->setText(render_->autoRedraw()
                      ? QString("Out of date: the last frame took %1 ms - Redraw (F5)").arg(lastMs, 0, 'f', 0)
                      : QString("Out of date - Redraw (F5)"));
}

void MainWindow::showError(const QString& text) {
  error_->setText(text);
  error_->setToolTip(text);
}

void MainWindow::resetView() {
  state_.resetView();
  showError({});
  syncWidgets(true);
  changed();
}

QString MainWindow::commandLine() const {
  std::vector<std::string> args{options_.zbufCommand, "render"};
  for (std::string& a : renderArguments(state_)) args.push_back(std::move(a));
  return q(shellCommand(args));
}

bool MainWindow::editsUnsaved() const {
  return !editor_.empty() && editor_.canUndo() && editor_.revision() != savedRevision_;
}

void MainWindow::showCommandLine() { files_->showCommand(commandLine(), editsUnsaved()); }

bool MainWindow::copyCommandLine() {
  QString note;
  if (editsUnsaved()) {
    QMessageBox box(QMessageBox::Warning, "Edits not in any file",
                    "The scene has edits that are not in any file, so the command line would draw " +
                        q(state_.scene()->source) + " as it was loaded or last saved, not the canvas.\n\n"
                        "Save the edited scene first, and copy a command line that names the saved file?",
                    QMessageBox::NoButton, this);
    box.setObjectName("copyCommandQuestion");
    QPushButton* save = box.addButton("Save, then copy", QMessageBox::AcceptRole);
    QPushButton* anyway = box.addButton("Copy without the edits", QMessageBox::DestructiveRole);
    box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(save);
    box.exec();
    if (box.clickedButton() == save) {
      if (!saveSceneAs()) return false;
    } else if (box.clickedButton() == anyway) {
      note = " (without the edits, which are in no file)";
    } else {
      return false;
    }
  }
  QApplication::clipboard()->setText(commandLine());
  showCommandLine();
  time_->setText("Copied" + note + ": " + commandLine());
  return true;
}

bool MainWindow::addToSuite(const QString& path, const QString& note) {
  // The command line "Copy command line" gives, as a case: the scene and camera, and every
  // view option but the depth format, which the suite's depth_formats choose.
  const std::vector<std::string> args = renderArguments(state_);
  if (!state_.scene() || state_.scene()->source.empty()) {
    showError("Add to suite: load a scene first");
    return false;
  }
  NewCase c;
  c.scene = args[0];
  c.camera = state_.cameraFile();
  c.note = note.isEmpty() ? "added in zbuf-view: " + commandLine().toStdString() : note.toStdString();
  c.view = withoutOptions({args.begin() + 1, args.end()}, {"--cam", "--depth-format"});
  const QFileInfo file(path);
  c.tags.push_back(file.absoluteDir().dirName().toStdString());
  try {
    writeCaseFile(path.toStdString(), c, true);  // the dialog has asked before replacing
  } catch (const std::exception& e) {
    showError("Add to suite: " + q(e.what()));
    return false;
  }
  time_->setText("Added " + path + ": run it with zbuf conform --suite " + file.absolutePath());
  return true;
}

void MainWindow::redraw() {
  RenderTask task;
  try {
    task.request = state_.request();
  } catch (const ViewError& e) {
    showError(q(e.what()));
    return;
  }
  task.progressive = render_->progressive();
  task.compare = render_->compare();
  referenceUsed_ = referenceUsed_ || task.compare;
  task.driver = options_.driver;
  task.threads = options_.threads;
  wantedSerial_ = task.request.serial;
  requested_.start();
  stale_->clear();
  time_->setText(task.request.samples > 1 ? QString("rendering %1 sample passes%2...")
                                                .arg(task.request.samples)
                                                .arg(task.compare ? ", then OpenGL's and the comparison" : "")
                                          : QString(task.compare ? "rendering, then OpenGL's and the comparison..." : "rendering..."));
  // The line above laid out and painted now, before the render thread starts: left to the
  // event loop, that work ran on one of the two cores the render was using.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  QCoreApplication::sendPostedEvents(window(), QEvent::UpdateRequest);
  worker_->submit(std::move(task));
  redrawEditViews();
}

void MainWindow::onFrame(std::shared_ptr<const Frame> frame) {
  if (frame->serial != wantedSerial_) return;  // a newer request is on its way
  const int w = frame->result.width, h = frame->result.height;
  if (!frame->error.empty()) showError("Render: " + q(frame->error));
  if (frame->result.rgb.empty()) {
    if (frame->final) {
      shown_ = frame;
      emit frameShown(true);
    }
    return;
  }
  QElapsedTimer display;
  display.start();
  canvas("color")->setImage(toQImage(w, h, frame->result.rgb));
  canvas("depth")->setImage(toQImage(w, h, frame->depthVis));
  if (!frame->final) {
    grid_->applyZoom();
    canvas("color")->repaint();
    time_->setText(QString("pass %1 of %2 (progressive), %3 ms so far").arg(frame->passesDone).arg(frame->passes)
                       .arg(double(requested_.nsecsElapsed()) / 1e6, 0, 'f', 0));
    emit frameShown(false);
    return;
  }
  grid_->showComparison(frame->comparison.has_value());
  if (frame->comparison) {
    canvas("gl")->setImage(toQImage(w, h, frame->comparison->theirs.rgb));
    canvas("mask")->setImage(toQImage(w, h, frame->comparison->comparison.mask));
  }
  grid_->applyZoom();
  bar_->setComparing(frame->comparison.has_value());
  grid_->mark(std::nullopt);  // the differences are this frame's now
  bar_->showDifference({});
  for (const auto& [name, c] : grid_->canvases())
    if (c->isVisible()) c->repaint();
  const double displayMs = double(display.nsecsElapsed()) / 1e6;
  shown_ = frame;
  updateOverlay();  // the selected node's widget, projected by this frame's matrices
  updateFrameLabel();

  // The median is of redraws of one job: a new scene, size or sample count starts it anew (an
  // edit keeps the soup's layout, and the job).
  const auto job = std::make_tuple(frame->request.scene->layout, w, h, frame->request.samples,
                                   frame->comparison.has_value());
  if (job != medianJob_) recentMs_.clear();
  medianJob_ = job;
  recentMs_.push_back(frame->redrawMs);
  while (recentMs_.size() > kMedianOf) recentMs_.pop_front();
  std::vector<double> sorted(recentMs_.begin(), recentMs_.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
  time_->setText(QString("Redraw: %1 ms (median of the last %2: %3 ms) - %4x%5, %6 sample%7%8; on screen in %9 ms")
                     .arg(frame->redrawMs, 0, 'f', 3)
                     .arg(n)
                     .arg(median, 0, 'f', 3)
                     .arg(w)
                     .arg(h)
                     .arg(frame->request.samples)
                     .arg(frame->request.samples == 1 ? "" : "s")
                     .arg(render_->progressive() && frame->request.samples > 1 ? " (progressive: averaging included)" : "")
                     .arg(displayMs, 0, 'f', 2) +
                 // The worker's other steps, and what the user waited: a slow frame says why.
                 QString("\nAlso: %1triangle ids %2%3; %4 ms from the request to the screen%5")
                     .arg(frame->prepareMs > 0 ? QString("preparing %1 ms, ").arg(frame->prepareMs, 0, 'f', 1) : QString())
                     .arg(frame->triangleIdsKnown() ? QString("%1 ms").arg(frame->idsMs, 0, 'f', 1)
                                                    : QString("drawn when a pixel is inspected"))
                     .arg(frame->comparison ? QString(", OpenGL and the comparison %1 ms").arg(frame->openglMs, 0, 'f', 1)
                                            : QString())
                     .arg(double(requested_.nsecsElapsed()) / 1e6, 0, 'f', 1)
                     .arg(loadMs_ > 0 ? QString("; the scene loaded in %1 ms").arg(loadMs_, 0, 'f', 1) : QString()));
  inspector_->showFrame(*frame);
  // The inspector shows the new frame's values at the pixel it showed.
  if (inspected_) showPixel(inspected_->x(), inspected_->y());
  emit frameShown(true);
}

void MainWindow::showPixel(int x, int y) {
  if (shown_ && inspector_->showPixel(*shown_, x, y)) inspected_ = QPoint(x, y);
}

bool MainWindow::saveFrame(const QString& what, const QString& path,
                           const std::function<void(const Frame&, const std::string&)>& write) {
  if (!shown_ || shown_->result.rgb.empty()) {
    showError(what + ": nothing has been drawn yet (press Redraw)");
    return false;
  }
  try {
    write(*shown_, path.toStdString());
  } catch (const std::exception& e) {
    showError(what + ": " + q(e.what()));
    return false;
  }
  time_->setText("Saved " + path);
  return true;
}

bool MainWindow::saveImage(const QString& path) {
  return saveFrame("Save image", path, [](const Frame& f, const std::string& file) {
    writeRgb8(file, f.result.width, f.result.height, f.result.rgb);
  });
}

bool MainWindow::saveDepth(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  const bool picture = ext == "png" || ext == "jpg" || ext == "jpeg";  // 8 bits cannot hold window z
  return saveFrame("Save depth", path, [picture](const Frame& f, const std::string& file) {
    if (picture) writeRgb8(file, f.result.width, f.result.height, f.depthVis);
    else writeDepth(file, f.result.width, f.result.height, f.result.depth);
  });
}

bool MainWindow::saveCamera(const QString& path) {
  Scene scene;
  try {
    scene.camera = state_.currentCamera();
  } catch (const ViewError& e) {
    showError("Save camera: " + q(e.what()));
    return false;
  }
  std::ofstream out(path.toStdString(), std::ios::binary);
  out << writeComposerAscii(scene);
  out.close();
  if (!out) {
    showError("Save camera: " + path + ": cannot write");
    return false;
  }
  time_->setText("Saved " + path + " (d2 is fitted again when it is loaded)");
  return true;
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  const QString absolute = QFileInfo(path).exists() ? QFileInfo(path).absoluteFilePath() : path;
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kRecentMax) recent.removeLast();
  settings.setValue("recent", recent);
  if (QFileInfo(path).exists()) settings.setValue("lastFolder", QFileInfo(path).absolutePath());
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& path : recent) {
    QAction* a = recentMenu_->addAction(path);
    connect(a, &QAction::triggered, this, [this, path] {
      if (path.endsWith(".cam", Qt::CaseInsensitive)) loadCamera(path);
      else loadScene(path);
    });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Edits not saved since the scene was loaded (or last saved): ask before they are lost.
  if (editsUnsaved()) {
    const auto answer = QMessageBox::question(
        this, "Unsaved edits", "The scene has edits that are not saved. Save them before closing?",
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) {
      event->ignore();
      return;
    }
    if (answer == QMessageBox::Save && !saveSceneAs()) {
      event->ignore();
      return;
    }
  }
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  if (auto* splitter = findChild<QSplitter*>("splitter")) settings.setValue("window/splitter", splitter->saveState());
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QString scene, camera;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (!url.isLocalFile()) continue;
    const QString path = url.toLocalFile();
    (path.endsWith(".cam", Qt::CaseInsensitive) ? camera : scene) = path;
  }
  if (scene.isEmpty() && camera.isEmpty()) return;
  event->acceptProposedAction();
  startLoad(scene, camera);
}

// --- Hierarchy editing (viewer/hierarchy_tools.h, docs/hierarchy.md) ---

namespace {
// Scenes larger than this are not copied into an editable hierarchy unless they came with
// one (the copy would double the memory of a scene of millions of triangles).
constexpr std::size_t kMaxFlatEditableTriangles = 1000000;
}  // namespace

void MainWindow::setupHierarchy() {
  gizmoDrag_ = {};
  meshDrag_ = {};
  savedRevision_ = 0;
  edited_.clear();
  const LoadedScene& s = *state_.scene();
  if (s.graph) {
    editor_ = HierarchyEditor(*s.graph);
  } else if (s.soup.size() <= kMaxFlatEditableTriangles) {
    editor_ = HierarchyEditor(graphFromScene(s.scene));
  } else {
    editor_ = HierarchyEditor();
    hierarchy_->setGraph(nullptr, QString("Hierarchy editing is off for a flat scene of more than %1 triangles "
                                          "(it would copy the scene); glTF files keep theirs")
                                      .arg(kMaxFlatEditableTriangles));
    updateOverlay();
    return;
  }
  hierarchy_->setGraph(&editor_.graph());
  hierarchy_->showState(editor_);
  updateOverlay();
}

void MainWindow::selectNode(int node) {
  editor_.select(node);
  hierarchy_->showState(editor_);
  updateOverlay();
}

void MainWindow::hierarchyEdited() {
  try {
    state_.replaceScene(edited_.update(*state_.scene(), editor_));
    for (EditViewSlot& slot : editViews_) slot.state.replaceScene(state_.scene());
  } catch (const std::exception& e) {
    showError(QString::fromStdString(e.what()));
    return;
  }
  hierarchy_->showState(editor_);
  showEditStatus({});
  showCommandLine();
  redraw();
}

void MainWindow::undoEdit() {
  if (editor_.undo()) hierarchyEdited();
}

void MainWindow::redoEdit() {
  if (editor_.redo()) hierarchyEdited();
}

bool MainWindow::saveHierarchy(const QString& path) {
  if (editor_.empty()) {
    showError("Nothing to save: this scene has no hierarchy to edit");
    return false;
  }
  try {
    saveGltf(editor_.graph(), path.toStdString(), state_.scene()->settings.sphereSlices,
             state_.scene()->settings.sphereStacks);
  } catch (const std::exception& e) {
    showError("Not saved: " + QString::fromStdString(e.what()));
    return false;
  }
  adoptSavedFile(path.toStdString());
  return true;
}

Gizmo MainWindow::selectedGizmo() const {
  const LoadedScene& s = *state_.scene();
  const double diagonal = s.soup.bounds.empty() ? 1.0 : glm::length(glm::dvec3(s.soup.bounds.hi - s.soup.bounds.lo));
  return gizmoFor(editor_.graph(), editor_.selected(), hierarchy_->worldFrame(), 0.2 * diagonal);
}

std::optional<QPointF> MainWindow::widgetPoint(const glm::dvec3& pWorld) const {
  if (!shown_) return std::nullopt;
  return canvasPoint(shown_->request.job, pWorld);
}

void MainWindow::updateOverlay() {
  Canvas* c = canvas("color");
  if (!c) return;
  if (editor_.empty() || editor_.selected() < 0 || !shown_) {
    c->setOverlay({});
    return;
  }
  const Gizmo g = gizmoDrag_.active() ? gizmoFor(editor_.graph(), editor_.selected(), hierarchy_->worldFrame(),
                                                 gizmoDrag_.gizmo().length)
                               : selectedGizmo();
  const RenderJob job = shown_->request.job;
  const Tool tool = hierarchy_->tool();
  const int axis = gizmoDrag_.active() ? gizmoDrag_.axis() : (tool == Tool::Trackball ? hierarchy_->constraint() : -1);
  c->setOverlay([job, g, tool, axis](QPainter& p) { paintGizmo(p, job, g, tool, axis); });
}

void MainWindow::canvasPressed(QPointF position, Qt::KeyboardModifiers modifiers) {
  gizmoDrag_ = {};
  const Tool tool = hierarchy_->tool();
  if (tool == Tool::Vertex || tool == Tool::Paint) {
    editPressed(0, position, modifiers);
    return;
  }
  if (editor_.empty() || editor_.selected() < 0 || !shown_ || tool == Tool::Select) return;
  // A press that misses the widget selects instead (pickNode).
  if (gizmoDrag_.press(editor_, tool, hierarchy_->constraint(), position, shown_->request.job, selectedGizmo()))
    updateOverlay();
}

void MainWindow::canvasDragged(QPointF position, Qt::KeyboardModifiers modifiers) {
  if (meshDrag_.active()) editDragged(0, position);
  if (gizmoDrag_.move(editor_, position, hierarchy_->snap() || (modifiers & Qt::ShiftModifier))) hierarchyEdited();
}

void MainWindow::canvasReleased() {
  if (meshDrag_.active()) editReleased();
  if (!gizmoDrag_.active()) return;
  gizmoDrag_.release(editor_);
  hierarchy_->showState(editor_);
  updateOverlay();
}

void MainWindow::pickNode(int x, int y) {
  if (gizmoDrag_.active() || editor_.empty() || !shown_) return;
  if (hierarchy_->tool() == Tool::Vertex || hierarchy_->tool() == Tool::Paint) return;
  const Frame& f = *shown_;
  const std::size_t k = std::size_t(y) * std::size_t(f.result.width) + std::size_t(x);
  const std::uint32_t id = k < f.triangleIds().size() ? f.triangleIds()[k] : 0;
  if (id == 0) {
    if (hierarchy_->tool() == Tool::Select) selectNode(-1);
    return;
  }
  const auto origin = f.request.scene->origins.find(id - 1);
  if (!origin) return;
  const std::vector<int>& objectNode = f.request.scene->objectNode;
  const int node = objectNode.empty() ? int(origin->object) + 1 : objectNode[origin->object];
  selectNode(node);
}

}  // namespace zbuf::viewer
