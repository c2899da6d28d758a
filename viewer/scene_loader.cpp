// Loading off the GUI thread. See scene_loader.h.
#include "viewer/scene_loader.h"

#include <mutex>
#include <string>

#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace zbuf::viewer {

// What a load in progress reports, read by a timer on the GUI thread.
struct SceneLoader::Status {
  std::mutex mutex;
  double fraction = 0;
  std::string stage;
};

SceneLoader::SceneLoader(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<LoadedFiles>::finished, this, [this] {
    LoadedFiles r = watcher_.result();
    busy_ = false;
    r.ms = double(clock_.nsecsElapsed()) / 1e6;
    emit finished(r);
  });
}

SceneLoader::~SceneLoader() { watcher_.waitForFinished(); }

void SceneLoader::start(const QString& scenePath, const QString& cameraPath, const SceneLoadSettings& settings) {
  auto status = std::make_shared<Status>();
  const std::string scene = scenePath.toStdString(), camera = cameraPath.toStdString();
  busy_ = true;
  ++serial_;
  clock_.start();
  // A newer load replaces the watched future: only the newest one's result is reported.
  watcher_.setFuture(QtConcurrent::run([=]() -> LoadedFiles {
    LoadedFiles r;
    r.scenePath = scenePath;
    r.cameraPath = cameraPath;
    try {
      if (!scene.empty())
        r.scene = loadSceneSource(scene, settings, [status](double f, const std::string& stage) {
          std::lock_guard lock(status->mutex);
          status->fraction = f;
          status->stage = stage;
        });
      if (!camera.empty()) r.camera = loadCameraFile(camera, settings);
    } catch (const std::exception& e) {
      r.error = QString::fromStdString(e.what());
    }
    return r;
  }));
  auto* poll = new QTimer(this);
  connect(poll, &QTimer::timeout, this, [this, poll, status, serial = serial_] {
    if (serial != serial_ || !busy_) {
      poll->deleteLater();
      return;
    }
    std::lock_guard lock(status->mutex);
    emit progress(status->fraction, QString::fromStdString(status->stage));
  });
  poll->start(100);
}

}  // namespace zbuf::viewer
