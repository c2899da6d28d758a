// The viewer's window, its geometry editing (docs/editing.md): the two orthographic edit
// views (each a ViewingState of its own, drawn on a render thread of its own, newest request
// wins), the vertex and paint tools' drags (mesh_drag.h) on the colour canvas and the edit
// views, and saving the edited scene.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <QLabel>
#include <QPainter>
#include <QPen>

#include "renderer/io/atomic_file.h"
#include "renderer/scene/composer.h"
#include "renderer/scene/gltf_hierarchy.h"
#include "renderer/scene/load_scene.h"
#include "viewer/main_window.h"

namespace zbuf::viewer {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

constexpr int kEditViewSize = 320;
constexpr std::size_t kMaxOutlinedTriangles = 20000;

}  // namespace

void MainWindow::setEditViews(bool shown, EditView first, EditView second) {
  {
    QSignalBlocker block(edit_);
    edit_->setViews(first, second);
  }
  if (edit_->viewsShown() != shown) edit_->setViewsShown(shown);  // emits viewsChanged
  else {
    setupEditViews(true);
    redraw();
  }
}

void MainWindow::setupEditViews(bool refit) {
  const bool shown = edit_->viewsShown();
  for (int i = 0; i < 2; ++i) {
    grid_->showEditView(i + 1, shown);
    EditViewSlot& slot = editViews_[std::size_t(i)];
    if (!shown) {
      slot.shown.reset();
      slot.wanted = 0;
      continue;
    }
    const EditView which = edit_->view(i);
    if (auto* title = findChild<QLabel*>(QString("title-edit%1").arg(i + 1)))
      title->setText(q(toString(which)) + " (orthographic): the vertex tool drags a vertex or a triangle in this plane");
    if (!refit && slot.state.scene() == state_.scene()) continue;
    try {
      slot.state.setScene(state_.scene());
      const EditViewSetup setup = editViewSetup(which, state_.scene()->soup.bounds, kEditViewSize, kEditViewSize);
      slot.state.setCameraFile(toString(which), setup.camera);
      slot.state.setProjection(setup.view.projection);
      slot.state.setView(setup.view);
    } catch (const std::exception& e) {
      showError("Edit view " + q(toString(which)) + ": " + q(e.what()));
    }
  }
}

void MainWindow::redrawEditViews() {
  if (!edit_ || !edit_->viewsShown()) return;
  for (EditViewSlot& slot : editViews_) {
    if (slot.state.scene() != state_.scene()) slot.state.replaceScene(state_.scene());
    slot.state.setColorMode(state_.colorMode());
    slot.state.setShading(state_.shading());
    try {
      slot.state.setLightDirection(state_.lightDirection());
      RenderTask task;
      task.request = slot.state.request();
      slot.wanted = task.request.serial;
      slot.worker->submit(std::move(task));
    } catch (const std::exception& e) {
      showError("Edit view: " + q(e.what()));
    }
  }
}

void MainWindow::onEditFrame(int view, std::shared_ptr<const Frame> frame) {
  EditViewSlot& slot = editViews_[std::size_t(view - 1)];
  if (frame->serial != slot.wanted || !frame->final) return;
  slot.shown = frame;
  if (!frame->result.rgb.empty()) {
    Canvas* c = canvas(QString("edit%1").arg(view));
    c->setImage(toQImage(frame->result.width, frame->result.height, frame->result.rgb));
    // The triangles' edges over the picture, so geometry seen edge-on (which covers no pixel)
    // shows where its vertices are; left out for scenes too large to outline at every repaint.
    if (frame->request.soup().size() <= kMaxOutlinedTriangles) {
      const std::shared_ptr<const LoadedScene> scene = frame->request.scene;
      const RenderJob job = frame->request.job;
      // The triangles an edit squashed to zero area are not drawn: a red ring marks each (the
      // first hundred), where its vertices are.
      std::vector<QPointF> squashed;
      for (const std::uint32_t t : degenerateTriangles(*scene)) {
        if (squashed.size() == 100) break;
        const auto vs = triangleVertices(*scene, editor_.graph(), t);
        if (!vs) continue;
        glm::dvec3 centre(0);
        for (const VertexRef& v : *vs) centre += worldPosition(editor_.graph(), v) / 3.0;
        if (const auto w = windowPoint(job, centre)) squashed.emplace_back(w->x, w->y);
      }
      c->setOverlay([scene, job, squashed](QPainter& p) {
        p.setPen(QPen(QColor(255, 255, 255, 90), 1));
        const std::vector<glm::vec3>& v = scene->soup.positions;
        for (std::size_t t = 0; t + 2 < v.size(); t += 3) {
          QPointF corner[3];
          bool ok = true;
          for (int k = 0; k < 3 && ok; ++k) {
            const auto w = windowPoint(job, glm::dvec3(v[t + std::size_t(k)]));
            ok = bool(w);
            if (w) corner[k] = QPointF(w->x, w->y);
          }
          if (ok) p.drawPolygon(corner, 3);
        }
        p.setPen(QPen(QColor(255, 40, 40), 2));
        p.setBrush(Qt::NoBrush);
        for (const QPointF& at : squashed) p.drawEllipse(at, 6, 6);
      });
    } else {
      c->setOverlay({});
    }
    c->repaint();
  }
  emit frameShown(true);
}

void MainWindow::showBrush() {
  const double radius = hierarchy_->tool() == Tool::Paint ? edit_->brush().radius : 0;
  for (const char* name : {"color", "edit1", "edit2"})
    if (Canvas* c = canvas(name)) c->setBrushRadius(radius);
}

void MainWindow::toolChanged() {
  updateOverlay();
  updateNavigationHint();
  showBrush();
  // Painted colours are materials: the random and id colours would hide them.
  if (hierarchy_->tool() == Tool::Paint &&
      (state_.colorMode() == ColorMode::Random || state_.colorMode() == ColorMode::Id)) {
    state_.setColorMode(ColorMode::Material);
    syncWidgets(false);
    showEditStatus("Painting shows in the material colours: the colour mode is now material");
    redraw();
  }
}

void MainWindow::editPressed(int view, QPointF position, Qt::KeyboardModifiers modifiers) {
  const std::shared_ptr<const Frame>& frame = view == 0 ? shown_ : editViews_[std::size_t(view - 1)].shown;
  if (!frame) {
    meshDrag_ = {};
    return;
  }
  const bool apart = edit_->apart() || (modifiers & Qt::AltModifier);
  showEdit(meshDrag_.press(editor_, hierarchy_->tool(), *frame, position, apart, edit_->brush(), *state_.scene()));
}

void MainWindow::editDragged(int, QPointF position) {
  showEdit(meshDrag_.move(editor_, position, edit_->brush(), *state_.scene()));
}

void MainWindow::editReleased() {
  if (!meshDrag_.active()) return;
  showEdit(meshDrag_.release(editor_));
  hierarchy_->showState(editor_);
}

void MainWindow::showEdit(const MeshDrag::Step& step) {
  if (!step.status.isEmpty()) showEditStatus(step.status);
  if (step.changed) hierarchyEdited();
}

void MainWindow::showEditStatus(const QString& what) {
  if (!what.isEmpty()) editWhat_ = what;
  QString text = editWhat_;
  const LoadedScene& scene = *state_.scene();
  const std::vector<std::uint32_t> squashed = degenerateTriangles(scene);
  if (!squashed.empty()) {
    QString first = QString::number(squashed[0]);
    if (const auto o = scene.origins.find(squashed[0]))
      first += QString(" (object %1, polygon %2)").arg(q(o->objectName.value_or(std::to_string(o->object)))).arg(o->polygon);
    text += QString("%1%2 degenerate triangle%3 (zero area, not drawn): the first is triangle %4")
                .arg(text.isEmpty() ? "" : ". ")
                .arg(squashed.size())
                .arg(squashed.size() == 1 ? "" : "s")
                .arg(first);
  }
  edit_->showStatus(text);
}

bool MainWindow::saveSceneAs() {
  const QString p = pickFile("Save the edited scene", "Composer (*.sc);;glTF 2.0 (*.gltf *.glb);;PLY (*.ply)", true);
  return !p.isEmpty() && saveScene(p, edit_->binary());
}

bool MainWindow::saveScene(const QString& path, bool binary) {
  if (editor_.empty()) {
    showError("Nothing to save: editing is off for this scene");
    return false;
  }
  const std::string file = path.toStdString();
  const LoadedScene& s = *state_.scene();
  try {
    if (isGltfName(file)) {
      saveGltf(editor_.graph(), file, s.settings.sphereSlices, s.settings.sphereStacks);
    } else if (hasExtension(file, ".ply")) {
      savePly(editor_.graph(), file, binary, s.settings.sphereSlices, s.settings.sphereStacks);
    } else {
      const Scene scene = sceneForSaving(editor_.graph());
      const std::string bytes = binary ? writeComposerBinary(scene) : writeComposerAscii(scene);
      writeFileAtomically(file, bytes);  // a failed save leaves the old file alone
    }
  } catch (const std::exception& e) {
    showError("Not saved: " + q(e.what()));
    return false;
  }
  adoptSavedFile(file);
  showEditStatus("Saved " + path);
  return true;
}

void MainWindow::adoptSavedFile(const std::string& file) {
  savedRevision_ = editor_.revision();
  // The saved file is now the scene's source: the command line and Add to suite name it, and
  // draw what the canvas shows.
  auto named = std::make_shared<LoadedScene>(*state_.scene());
  named->source = file;
  state_.replaceScene(std::move(named));
  showError({});
  showCommandLine();
}

}  // namespace zbuf::viewer
