// Scene and camera files loaded off the GUI thread (renderer/session/viewing_state.h:
// loadSceneSource, loadCameraFile). In: the files or generator specs and the load settings;
// out: the loaded values or the error naming the file and the place, with the time it took,
// and the load's progress by stage while it runs. The newest load wins: a load started while
// another runs replaces it, and only its result is reported.
#pragma once

#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "renderer/session/viewing_state.h"

namespace zbuf::viewer {

struct LoadedFiles {
  std::shared_ptr<const LoadedScene> scene;  // null when no scene was asked for
  std::optional<Camera> camera;
  QString scenePath, cameraPath;
  QString error;  // empty when both loaded
  double ms = 0;  // from the start to the result
};

class SceneLoader : public QObject {
  Q_OBJECT
 public:
  explicit SceneLoader(QObject* parent = nullptr);
  ~SceneLoader() override;  // waits for a load in progress (it never touches a widget)

  // Either path may be empty: a scene alone, a camera alone, or both.
  void start(const QString& scenePath, const QString& cameraPath, const SceneLoadSettings& settings);
  bool busy() const { return busy_; }

 signals:
  void progress(double fraction, const QString& stage);  // every tenth of a second while it runs
  void finished(const zbuf::viewer::LoadedFiles& result);

 private:
  struct Status;
  QFutureWatcher<LoadedFiles> watcher_;
  std::uint64_t serial_ = 0;
  bool busy_ = false;
  QElapsedTimer clock_;
};

}  // namespace zbuf::viewer
