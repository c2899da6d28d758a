// The Files tab: a button for each of the window's file actions (load, save, copy the command
// line, add to a suite), each named as its action and showing its shortcut, and the `zbuf
// render` command line that reproduces the canvas, marked when edits are in no file.
#pragma once

#include <vector>

#include <QAction>
#include <QGroupBox>
#include <QLineEdit>

namespace zbuf::viewer {

class FilesPanel : public QGroupBox {
  Q_OBJECT
 public:
  // A button per action, two to a row, named as the action without "action-".
  explicit FilesPanel(const std::vector<QAction*>& actions, QWidget* parent = nullptr);

  // `stale`: the command draws the scene as it was loaded or last saved, not the edited one.
  void showCommand(const QString& command, bool stale);

 private:
  QLineEdit* command_ = nullptr;
};

}  // namespace zbuf::viewer
