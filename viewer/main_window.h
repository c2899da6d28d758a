// The viewer's window: a thin layer over the viewing state (renderer/session). Its panels
// (view_panel.h, render_panel.h, timeline_panel.h, hierarchy_tools.h, edit_tools.h,
// files_panel.h, canvas_bar.h, inspector_panel.h) set the state and show what it holds; the
// navigation controller (navigation_controller.h) turns the mouse into slider values. The
// window composes them: Redraw hands the state's request to the render thread
// (viewer/render_worker.h) and the canvases show the frame that comes back: the colour image,
// the depth visualization and, with "Compare with OpenGL", the OSMesa picture and the
// difference mask. Scene and camera files load off the GUI thread; a bad file or an
// impossible view is reported in the window and leaves the scene, camera and sliders as they
// were. main_window_canvas.cpp holds the canvases' zoom and differences, main_window_editing.cpp
// the geometry edits.
#pragma once

#include <array>
#include <tuple>
#include <vector>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include "renderer/session/edited_scene.h"
#include "renderer/session/hierarchy_editor.h"
#include "renderer/session/render_options.h"
#include "renderer/session/viewing_state.h"
#include "viewer/canvas.h"
#include "viewer/canvas_bar.h"
#include "viewer/canvas_grid.h"
#include "viewer/edit_tools.h"
#include "viewer/files_panel.h"
#include "viewer/gizmo_drag.h"
#include "viewer/hierarchy_tools.h"
#include "viewer/inspector_panel.h"
#include "viewer/mesh_drag.h"
#include "viewer/navigation_controller.h"
#include "viewer/render_panel.h"
#include "viewer/render_worker.h"
#include "viewer/scene_loader.h"
#include "viewer/timeline_panel.h"
#include "viewer/view_panel.h"

namespace zbuf::viewer {

struct ViewerOptions {
  SceneLoadSettings loadSettings;
  int threads = 1;
  bool compare = false;
  std::string driver = "llvmpipe";
  bool autoRedraw = false;        // redraw on every change, however slow (--auto-redraw)
  bool redrawWhenCheap = true;    // redraw on every change while a redraw takes under 50 ms
  double zoom = 0;                // the canvases' zoom at start (0: fit the pane)
  bool progressive = false;
  std::string zbufCommand = "zbuf";  // how "Copy command line" names the CLI
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(ViewerOptions options, QWidget* parent = nullptr);
  ~MainWindow() override;

  ViewingState& state() { return state_; }
  // The frame on the canvases (null before the first).
  const std::shared_ptr<const Frame>& frame() const { return shown_; }
  QString errorText() const { return error_->text(); }
  QString pixelInfo() const { return inspector_->pixelText(); }
  QString commandLine() const;  // "zbuf render ..." for the current state
  bool idle() const;            // nothing loading, and the last request's frame is shown
  // What asks the user for a file name (title, filter, save or open; empty: cancelled). The
  // default is QFileDialog's; a test answers in its place.
  using FilePicker = std::function<QString(const QString& title, const QString& filter, bool save)>;
  void setFilePicker(FilePicker picker) { filePicker_ = std::move(picker); }
  Canvas* canvas(const QString& name) const;
  // The hierarchy being edited (docs/hierarchy.md); empty when the scene has none to edit.
  const HierarchyEditor& hierarchy() const { return editor_; }
  // How the edits' scenes were made: patched, copied, rebuilt and why (session/edited_scene.h).
  const EditedScene::Counts& editUpdates() const { return edited_.counts(); }
  HierarchyPanel* hierarchyPanel() const { return hierarchy_; }
  // The world point of the selected node's widget on the colour canvas, or nullopt.
  std::optional<QPointF> widgetPoint(const glm::dvec3& pWorld) const;
  Gizmo selectedGizmo() const;
  // Geometry editing (docs/editing.md): the panel, and the frame on edit view 1 or 2 (null
  // before the first, or while the views are hidden).
  EditPanel* editPanel() const { return edit_; }
  const std::shared_ptr<const Frame>& editFrame(int view) const { return editViews_[std::size_t(view - 1)].shown; }

 public slots:
  // What the buttons call once their dialogs have named the files. Each loads off the GUI
  // thread and redraws when it is done; on an error the window says so and keeps the rest.
  void loadScene(const QString& path);
  // View > New from generator: the dialog (opened on `kind` if given); OK loads its spec.
  bool newFromGenerator(const QString& kind = {});
  void loadCamera(const QString& path);
  void loadBoth(const QString& scenePath, const QString& cameraPath);
  void redraw();
  void resetView();
  // Copies commandLine(). With edits not in any file, asks first: save them (the command then
  // names the saved file), copy the command without them, or cancel (false: nothing copied).
  bool copyCommandLine();
  bool saveImage(const QString& path);
  bool saveDepth(const QString& path);
  bool saveCamera(const QString& path);
  // Writes the current view as a conformance case (harness/suite.h): the arguments of "Copy
  // command line" without the depth format; `note` empty: the command line.
  bool addToSuite(const QString& path, const QString& note = {});
  // Makes the state the main view, as --d1 etc. on the command line would.
  void applyView(const ViewParams& view);
  // The loaded scene drawn as `zbuf render` with these options draws it (the canvas, modes,
  // sliders, light, lens, what moves and the time). On an error the window says so and
  // returns false, and the options are applied up to the one at fault.
  bool applyOptions(const RenderOptions& options);
  void setCompare(bool on);
  // Perspective or a parallel projection, as the projection controls set it.
  void setProjection(const ProjectionParams& projection);
  // The view in which the whole scene is inside the view volume (renderer/session/navigation.h),
  // as the F key and View > Fit view give it; also on loading a scene without a camera.
  void fitView();
  // Every canvas's zoom: screen pixels per picture pixel, or 0 to fit the colour picture in
  // its pane (the zoom box: fit, 1:1, 2x, 4x, 8x; Ctrl+wheel steps through them).
  void setCanvasZoom(double scale);
  double canvasZoom() const;
  // Compare mode: the next pixel of the chosen class (the box beside the button: real errors,
  // or one class) after the marked one, around at the end; it is marked on every canvas,
  // centred in each pane and shown in the inspector. False when there is none.
  bool nextDifference();
  std::optional<QPoint> markedPixel() const { return grid_->marked(); }
  // As a click on pixel (x, y) of the colour canvas (column, row from the top) does.
  void inspectPixel(int x, int y) { showPixel(x, y); }
  void selectNode(int node);
  bool saveHierarchy(const QString& path);
  // The edited scene: glTF for .gltf and .glb, PLY for .ply, else Composer (ASCII, or binary
  // when asked); written beside the target and renamed over it. On an error the window says so.
  bool saveScene(const QString& path, bool binary = false);
  void setEditViews(bool shown, EditView first, EditView second);
  void undoEdit();
  void redoEdit();
  // A keyframe file (docs/animation.md) for the loaded scene: the timeline goes to its first
  // frame. On an error the window says so (file, line, column) and keeps what it had.
  bool loadKeys(const QString& path);
  void clearKeys();
  // What moves, as --motion or --keys gave it on the command line.
  bool setAnimation(std::shared_ptr<const Animation> animation, std::vector<std::string> arguments);
  // The timeline: go to a frame, step by whole frames, play (one frame after another at the
  // file's frames per second, each drawn off the GUI thread before the next), pause.
  void setFrame(double frame);
  void stepFrame(int delta);
  void setPlaying(bool on);
  bool playing() const { return playTimer_.isActive(); }

 signals:
  // A whole frame is on the canvases (final: all passes; and the comparison when asked).
  void frameShown(bool final);
  void loadFinished(bool ok);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:

  void buildUi();
  void buildPanels(QVBoxLayout* column);
  void buildCanvases(QWidget* right);
  void buildMenus();
  // A panel's change: taken (clear the error, show the state, redraw if cheap) or refused.
  template <class Panel>
  void connectPanel(Panel* panel);
  void panelEdited();
  void panelRefused(const QString& why);
  // A window-wide shortcut named action-NAME (the menus sort actions by that name).
  QAction* addShortcut(const QString& name, const QString& text, const QKeySequence& key, std::function<void()> fn);
  void startLoad(const QString& scenePath, const QString& cameraPath);
  void finishLoad(const LoadedFiles& loaded);
  void syncWidgets(bool recentre);
  void changed();  // the state changed: redraw if auto-redraw is on
  void showError(const QString& text);
  void navigate(const ViewParams& view);  // a mouse step: the sliders' values, then a redraw
  void updateNavigationHint();  // which buttons navigate with the tool chosen
  void showCommandLine();     // the command box, marked when edits are in no file
  bool editsUnsaved() const;
  void adoptSavedFile(const std::string& file);  // the scene's source from now on  // edits since the scene was loaded or last saved
  void onFrame(std::shared_ptr<const Frame> frame);
  void showPixel(int x, int y);
  void addRecent(const QString& path);
  std::pair<int, int> timelineRange() const;  // the animation's frames, first and last
  void playTick();
  void updateFrameLabel();
  void rebuildRecentMenu();
  void setupHierarchy();
  void hierarchyEdited();  // re-flatten the edited graph, adopt it, redraw, refresh the panel
  void canvasPressed(QPointF position, Qt::KeyboardModifiers modifiers);
  void canvasDragged(QPointF position, Qt::KeyboardModifiers modifiers);
  void canvasReleased();
  void pickNode(int x, int y);
  // Editing (main_window_editing.cpp): view 0 is the colour canvas, 1 and 2 the edit views.
  void setupEditViews(bool refit);
  void redrawEditViews();
  void onEditFrame(int view, std::shared_ptr<const Frame> frame);
  void editPressed(int view, QPointF position, Qt::KeyboardModifiers modifiers);
  void editDragged(int view, QPointF position);
  void editReleased();
  void showEdit(const MeshDrag::Step& step);  // a mesh drag's step: its status, and the scene following
  void showEditStatus(const QString& what);
  void toolChanged();
  void showBrush();  // the brush outlined on the canvases while the paint tool is chosen
  bool saveSceneAs();  // a file dialog, then saveScene; false when cancelled or not saved
  void updateOverlay();
  QString pickFile(const QString& title, const QString& filter, bool save);
  // Writes the frame on the canvases with `write`, or says in the window why not.
  bool saveFrame(const QString& what, const QString& path,
                 const std::function<void(const Frame&, const std::string&)>& write);

  ViewerOptions options_;
  FilePicker filePicker_;
  ViewingState state_;
  std::unique_ptr<RenderWorker> worker_;
  std::shared_ptr<const Frame> shown_;
  std::uint64_t wantedSerial_ = 0;
  std::deque<double> recentMs_;
  bool referenceUsed_ = false;  // OSMesa has picked its driver for this process

  SceneLoader* loader_ = nullptr;

  ViewPanel* view_ = nullptr;
  RenderPanel* render_ = nullptr;
  TimelinePanel* timeline_ = nullptr;
  FilesPanel* files_ = nullptr;
  CanvasBar* bar_ = nullptr;
  CanvasGrid* grid_ = nullptr;
  InspectorPanel* inspector_ = nullptr;
  NavigationController* navigation_ = nullptr;
  QLabel *error_ = nullptr, *time_ = nullptr, *sceneLabel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QString keysFile_;
  QTimer playTimer_;

  HierarchyPanel* hierarchy_ = nullptr;
  HierarchyEditor editor_;
  EditedScene edited_;  // editor_'s scene, patched a step at a time
  GizmoDrag gizmoDrag_;

  std::optional<QPoint> inspected_;  // the pixel the inspector shows, shown again for each new frame
  QLabel *navigationHint_ = nullptr, *stale_ = nullptr;
  // The job the median of redraw times belongs to: a new scene, size or sample count starts anew.
  std::tuple<std::uint64_t, int, int, int, bool> medianJob_{};  // the soup's layout, canvas, samples, compare
  QElapsedTimer requested_;  // since the newest redraw request
  double loadMs_ = 0;

  EditPanel* edit_ = nullptr;
  struct EditViewSlot {
    ViewingState state;
    std::unique_ptr<RenderWorker> worker;
    std::shared_ptr<const Frame> shown;
    std::uint64_t wanted = 0;
  };
  std::array<EditViewSlot, 2> editViews_;
  MeshDrag meshDrag_;
  QString editWhat_;  // what the last edit did, shown with the degenerate count
  std::uint64_t savedRevision_ = 0;  // the editor's revision when last loaded or saved
};

}  // namespace zbuf::viewer
