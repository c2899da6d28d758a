// One of the viewer's sliders. See slider_row.h.
#include "viewer/slider_row.h"

#include <charconv>
#include <cmath>

#include <glm/geometric.hpp>

#include <QHBoxLayout>
#include <QSignalBlocker>

#include "renderer/session/viewing_state.h"

namespace zbuf::viewer {
namespace {

// Seven significant digits: enough to read and edit; the exact value is in the tooltip and
// in "Copy command line".
QString display(double v) { return QString::number(v, 'g', 7); }

}  // namespace

SliderRow::SliderRow(const QString& name, const QString& label, const QString& tip, QWidget* parent)
    : QWidget(parent), slider_(new QSlider(Qt::Horizontal, this)), field_(new QLineEdit(this)) {
  setObjectName("slider-" + name);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* text = new QLabel(label, this);
  text->setMinimumWidth(90);
  text->setToolTip(tip);
  slider_->setRange(0, kTrack);
  slider_->setObjectName("track");
  slider_->setToolTip(tip);
  field_->setObjectName("value");
  field_->setMaximumWidth(110);
  field_->setToolTip(tip + " (type a number, then Enter)");
  layout->addWidget(text);
  layout->addWidget(slider_, 1);
  layout->addWidget(field_);
  // valueChanged (not sliderMoved) so that keys, wheel and clicks on the track count too;
  // programmatic changes are blocked in setValue.
  connect(slider_, &QSlider::valueChanged, this, [this](int position) {
    const double v = mapping_.fromPosition(position);
    value_ = v;
    {
      QSignalBlocker block(field_);
      shown_ = display(v);
      field_->setText(shown_);
    }
    emit edited(v);
  });
  connect(field_, &QLineEdit::editingFinished, this, [this] {
    if (field_->text() == shown_) return;  // shown rounded; the value is exact behind it
    const std::string text = field_->text().trimmed().toStdString();
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
      emit invalid(field_->text());
      setValue(value_);
      return;
    }
    if (mapping_.integer) v = std::round(v);
    if (v == value_) return;
    emit edited(v);
  });
}

void SliderRow::setMapping(const SliderMapping& mapping) {
  mapping_ = mapping;
  setValue(value_);
}

void SliderRow::setValue(double value) {
  value_ = value;
  QSignalBlocker blockSlider(slider_);
  QSignalBlocker blockField(field_);
  slider_->setValue(mapping_.toPosition(value));
  shown_ = display(value);
  field_->setText(shown_);
  field_->setToolTip(QString::fromStdString(roundTripDecimal(value)));
}

std::map<QString, SliderRow*> addSliderRows(QLayout* layout, QWidget* parent, const std::vector<SliderSpec>& rows,
                                            const std::function<void(const QString& name, double value)>& edited,
                                            const std::function<void(const QString& message)>& notANumber) {
  std::map<QString, SliderRow*> out;
  for (const SliderSpec& spec : rows) {
    auto* row = new SliderRow(spec.name, spec.label, spec.tip, parent);
    layout->addWidget(row);
    out[spec.name] = row;
    QObject::connect(row, &SliderRow::edited, parent, [edited, n = spec.name](double v) { edited(n, v); });
    QObject::connect(row, &SliderRow::invalid, parent,
                     [notANumber, n = spec.name](const QString& t) { notANumber(n + ": '" + t + "' is not a number"); });
  }
  return out;
}

double sceneReach(const ViewingState& state) {
  const Bounds3& bounds = state.scene()->soup.bounds;
  const double d1 = state.view().d1;
  const double reach = bounds.empty() ? d1 : glm::length(bounds.hi - bounds.lo);
  return reach > 0 && std::isfinite(reach) ? reach : d1;
}

}  // namespace zbuf::viewer
