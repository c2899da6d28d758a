// The Files tab. See files_panel.h.
#include "viewer/files_panel.h"

#include <QGridLayout>
#include <QPushButton>

namespace zbuf::viewer {

FilesPanel::FilesPanel(const std::vector<QAction*>& actions, QWidget* parent) : QGroupBox("Files", parent) {
  setObjectName("filesPanel");
  auto* grid = new QGridLayout(this);
  int k = 0;
  for (QAction* action : actions) {
    auto* button = new QPushButton(action->text(), this);
    button->setObjectName(action->objectName().mid(int(qstrlen("action-"))));
    button->setToolTip(action->text() + " (" + action->shortcut().toString(QKeySequence::NativeText) + ")");
    connect(button, &QPushButton::clicked, action, &QAction::trigger);
    grid->addWidget(button, k / 2, k % 2);
    ++k;
  }
  command_ = new QLineEdit(this);
  command_->setObjectName("command");
  command_->setReadOnly(true);
  command_->setToolTip("The zbuf render command that reproduces the current picture");
  grid->addWidget(command_, k / 2 + 1, 0, 1, 2);
}

void FilesPanel::showCommand(const QString& command, bool stale) {
  command_->setText(command);
  command_->setCursorPosition(0);
  // The command names the scene's file, which edits not saved are not in: it would draw
  // another picture, so the box says so rather than look like the truth.
  command_->setStyleSheet(stale ? "QLineEdit { background: #fff3c4 }" : "");
  command_->setToolTip(stale ? "The edits are not in any file: this command draws the scene as it was loaded or last "
                               "saved. Save the scene (Copy command line offers to) for a command that draws the canvas."
                             : "The zbuf render command that reproduces the current picture");
}

}  // namespace zbuf::viewer
