// The bar above the canvases. See canvas_bar.h.
#include "viewer/canvas_bar.h"

#include <algorithm>

#include <QHBoxLayout>

namespace zbuf::viewer {
namespace {

// After the first choice, all real errors, these one at a time.
constexpr PixelClass kDifferenceClasses[] = {PixelClass::Edge,  PixelClass::Tie,   PixelClass::Missing, PixelClass::Extra,
                                             PixelClass::Wrong, PixelClass::Depth, PixelClass::Gap};

bool wanted(PixelClass c, int choice) {
  if (choice <= 0) return isRealError(c);
  return std::size_t(choice - 1) < std::size(kDifferenceClasses) && c == kDifferenceClasses[choice - 1];
}

}  // namespace

QStringList differenceChoices() {
  QStringList choices{"real errors"};
  for (const PixelClass c : kDifferenceClasses) choices << toString(c);
  return choices;
}

std::optional<DifferenceStep> nextDifference(const std::vector<PixelClass>& classes, int choice,
                                             std::optional<std::size_t> after) {
  const std::size_t start = after ? *after + 1 : 0;
  std::size_t count = 0, rank = 0;
  std::optional<std::size_t> found, first;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (!wanted(classes[i], choice)) continue;
    ++count;
    if (!first) first = i;
    if (!found && i >= start) found = i, rank = count;
  }
  if (!found && first) found = first, rank = 1;  // past the last: around to the first
  if (!found) return std::nullopt;
  return DifferenceStep{*found, rank, count};
}

CanvasBar::CanvasBar(const QStringList& differenceClasses, QWidget* parent) : QWidget(parent) {
  setObjectName("canvasBar");
  auto* bar = new QHBoxLayout(this);
  bar->setContentsMargins(0, 0, 0, 0);
  zoom_ = new QComboBox(this);
  zoom_->setObjectName("zoom");
  zoom_->addItems({"fit", "1:1", "2x", "4x", "8x"});
  zoom_->setToolTip("Every canvas's zoom, pixels drawn as blocks (Ctrl+wheel steps through these)");
  connect(zoom_, &QComboBox::currentIndexChanged, this, &CanvasBar::zoomChosen);
  zoomScale_ = new QLabel(this);
  zoomScale_->setObjectName("zoomScale");
  zoomScale_->setMinimumWidth(44);
  magnifier_ = new QCheckBox("magnifier", this);
  magnifier_->setObjectName("magnifier");
  magnifier_->setToolTip("21 x 21 pixels around the mouse at 8x, beside it");
  connect(magnifier_, &QCheckBox::toggled, this, &CanvasBar::magnifierToggled);
  trackball_ = new QCheckBox("trackball", this);
  trackball_->setObjectName("trackball");
  trackball_->setToolTip("A drag turns the view as a ball under the mouse (Shoemake's arcball: rz too), not by rx "
                         "and ry; either way the result is the sliders' angles");
  connect(trackball_, &QCheckBox::toggled, this, &CanvasBar::trackballToggled);
  nextDifference_ = new QPushButton("Next difference", this);
  nextDifference_->setObjectName("nextDifference");
  nextDifference_->setToolTip("The next pixel of this class in the comparison: marked, centred, inspected (F6)");
  connect(nextDifference_, &QPushButton::clicked, this, &CanvasBar::nextDifferenceRequested);
  differenceClass_ = new QComboBox(this);
  differenceClass_->setObjectName("differenceClass");
  differenceClass_->addItems(differenceClasses);
  connect(differenceClass_, &QComboBox::currentIndexChanged, this, &CanvasBar::differenceClassChanged);
  for (QWidget* w : std::initializer_list<QWidget*>{new QLabel("zoom", this), zoom_, zoomScale_, magnifier_, trackball_,
                                                    nextDifference_, differenceClass_})
    bar->addWidget(w);
  difference_ = new QLabel(this);
  difference_->setObjectName("difference");
  difference_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  bar->addWidget(difference_, 1);
}

void CanvasBar::stepZoom(int delta) {
  zoom_->setCurrentIndex(std::clamp(zoom_->currentIndex() + delta, 0, zoom_->count() - 1));
}

void CanvasBar::showZoomScale(double scale) { zoomScale_->setText(QString("%1%").arg(scale * 100, 0, 'f', 0)); }

void CanvasBar::setComparing(bool on) {
  nextDifference_->setEnabled(on);
  differenceClass_->setEnabled(on);
}

}  // namespace zbuf::viewer
