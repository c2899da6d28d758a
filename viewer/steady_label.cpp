// The viewer's steady labels. See steady_label.h.
#include "viewer/steady_label.h"

#include <algorithm>

#include <QEvent>
#include <QResizeEvent>

namespace zbuf::viewer {

SteadyLabel::SteadyLabel(const QString& name, bool wrap, QWidget* parent)
    : QWidget(parent), label_(new QLabel(this)), wrap_(wrap) {
  label_->setObjectName(name);
  label_->setWordWrap(wrap);
  label_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  // A wrapped line takes the width its column gives it and asks for none; one line asks for its text's.
  setSizePolicy(wrap ? QSizePolicy::Ignored : QSizePolicy::Fixed, QSizePolicy::Fixed);
  fit(false);
}

bool SteadyLabel::event(QEvent* event) {
  // The label's updateGeometry posts this to its parent when that parent has no layout.
  if (event->type() == QEvent::LayoutRequest) fit(false);
  return QWidget::event(event);
}

void SteadyLabel::resizeEvent(QResizeEvent* event) {
  label_->setGeometry(rect());
  QWidget::resizeEvent(event);
  // A new width: the wrapped text's lines are counted again, and the room may shrink (before
  // the first layout the box had some default width, and the text as many lines as that gave).
  if (wrap_ && event->size().width() != event->oldSize().width()) fit(true);
}

void SteadyLabel::fit(bool mayShrink) {
  const int oneLine = label_->fontMetrics().lineSpacing();
  const QSize need = wrap_ ? QSize(0, std::max(oneLine, label_->heightForWidth(std::max(1, width()))))
                          : label_->sizeHint().expandedTo(QSize(0, oneLine));
  const QSize room = mayShrink ? need : room_.expandedTo(need);
  if (room == room_) return;
  room_ = room;
  updateGeometry();
}

}  // namespace zbuf::viewer
