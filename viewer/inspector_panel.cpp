// The counts, the comparison and the pixel inspector. See inspector_panel.h.
#include "viewer/inspector_panel.h"

#include <QVBoxLayout>

namespace zbuf::viewer {

InspectorPanel::InspectorPanel(QWidget* parent) : QScrollArea(parent) {
  setObjectName("info");
  setWidgetResizable(true);
  setFixedHeight(150);
  auto* info = new QWidget(this);
  setWidget(info);
  auto* column = new QVBoxLayout(info);
  for (auto** label : {&counts_, &comparison_, &pixel_}) {
    *label = new QLabel(info);
    (*label)->setWordWrap(true);
    (*label)->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(*label);
  }
  column->addStretch(1);
  counts_->setObjectName("counts");
  comparison_->setObjectName("compareCounts");
  pixel_->setObjectName("pixelInfo");
  pixel_->setText("Hover over or click a pixel to see its triangle and depth.");
}

}  // namespace zbuf::viewer
