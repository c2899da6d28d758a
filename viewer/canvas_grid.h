// The canvases, each in a scrolling pane under a one-line title: zbuf's colour and depth,
// OpenGL's picture and the difference mask (shown with the comparison), and the two edit
// views (shown while editing). They zoom and scroll together: a zoom (or fit, the colour
// picture whole in its pane, enlarged by whole pixels only) and a scroll in one pane is every
// pane's, and a marked pixel is marked on each canvas of the frame.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include <QPoint>
#include <QScrollArea>
#include <QWidget>

#include "viewer/canvas.h"

namespace zbuf::viewer {

class CanvasGrid : public QWidget {
  Q_OBJECT
 public:
  explicit CanvasGrid(QWidget* parent = nullptr);

  // "color", "depth", "gl", "mask", "edit1", "edit2"; null for another name.
  Canvas* canvas(const QString& name) const;
  QScrollArea* area(const QString& name) const;
  const std::map<QString, Canvas*>& canvases() const { return canvases_; }
  QSize paneSize() const;  // the colour canvas's visible pane
  void showComparison(bool on);
  void showEditView(int view, bool on);  // view 1 or 2

  // Screen pixels per picture pixel, or 0: fit.
  void setZoom(double scale);
  double zoom() const;  // the scale in force
  void applyZoom();     // again: a new picture, or the pane resized
  void centreOn(QPoint pixel);
  // Marks the pixel on the frame's canvases (not the edit views, which have their own frames).
  void mark(std::optional<QPoint> pixel);
  std::optional<QPoint> marked() const { return marked_; }
  void setMagnifier(bool on);

 signals:
  void zoomApplied(double scale);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void syncScrolling(QScrollArea* from);

  std::map<QString, Canvas*> canvases_;
  std::map<QString, QScrollArea*> areas_;
  std::map<QString, QWidget*> boxes_;
  double zoomScale_ = 0;
  bool syncing_ = false;
  std::optional<QPoint> marked_;
};

}  // namespace zbuf::viewer
