// The viewer's labels that change at every redraw (the time line, the "out of date" note): a
// QLabel in a box whose size changes only when a text needs more room than the box has.
//
// Why: Qt lays out every ancestor up to the main window whenever a label in a layout may have a
// new size (QLabel::setText calls updateGeometry, and QLayout::activate ends in its own widget's
// updateGeometry, up the chain), and the main window's layout then starts a zero-length geometry
// animation of its central widget. The time line changes as a redraw is requested and again as
// its frame arrives; that work ran on the GUI thread beside the render, on one of the two cores
// the render was using (docs/viewer.md). A widget without a layout receives its child's layout
// request and nothing goes further unless the box grows: to the label's height for the box's
// width (a wrapped label) or to its size hint (one line). A text change never shrinks it, so
// the panel below it does not jump as the text goes from two lines to one and back; a new
// width fits a wrapped label to its text again.
#pragma once

#include <QLabel>
#include <QSize>
#include <QWidget>

namespace zbuf::viewer {

class SteadyLabel : public QWidget {
 public:
  // The label is made here, named `name` (what tests and scripts find), word-wrapped or one line.
  SteadyLabel(const QString& name, bool wrap, QWidget* parent);
  QLabel* label() const { return label_; }

  QSize sizeHint() const override { return room_; }
  QSize minimumSizeHint() const override { return room_; }

 protected:
  bool event(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  // room_ = what the text needs, or the larger of that and room_; lays out again only on a change.
  void fit(bool mayShrink);

  QLabel* label_;
  bool wrap_;
  QSize room_{0, 0};
};

}  // namespace zbuf::viewer
