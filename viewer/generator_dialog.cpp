// View > New from generator. See generator_dialog.h.
#include "viewer/generator_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>

namespace zbuf::viewer {

const std::vector<GeneratorKind>& generatorKinds() {
  // The specs of docs/primitives.md and docs/hierarchy.md; a field left as it is gives the
  // default the docs name.
  static const std::vector<GeneratorKind> kinds = {
      {"sphere", "a closed unit sphere", {"slices", "stacks"}, {"24", "12"}, "sphere:%1x%2"},
      {"grid", "a flat grid of squares on [-1, 1]^2 at z = 0, facing +z", {"columns", "rows"}, {"10", "10"}, "grid:%1x%2"},
      {"random", "triangles with centres uniform in [-1, 1]^3", {"triangles", "seed", "size"}, {"1000", "1", "0.1"},
       "random:%1:seed=%2:size=%3"},
      {"teapot", "the Utah teapot, N x N quads per patch", {"N"}, {"8"}, "teapot:%1"},
      {"ellipsoid", "semi-axes A, B, C along x, y, z", {"A", "B", "C", "slices", "stacks"}, {"1", "0.7", "0.5", "24", "12"},
       "ellipsoid:%1,%2,%3,%4x%5"},
      {"cylinder", "radius R, height H along z, flat caps", {"R", "H", "slices", "stacks"}, {"0.5", "1.5", "24", "4"},
       "cylinder:%1,%2,%3x%4"},
      {"cone", "base radius R, height H along z", {"R", "H", "slices", "stacks"}, {"0.6", "1.5", "24", "4"},
       "cone:%1,%2,%3x%4"},
      {"paraboloid", "z = H (rho/R)^2 - H/2, closed by a lid", {"R", "H", "slices", "stacks"}, {"0.8", "1.2", "24", "8"},
       "paraboloid:%1,%2,%3x%4"},
      {"torus", "a tube of radius r around a circle of radius R", {"R", "r", "slices", "stacks"}, {"1", "0.3", "32", "16"},
       "torus:%1,%2,%3x%4"},
      {"terrain", "diamond-square heights over [-1, 1]^2", {"seed", "depth", "roughness", "height"},
       {"1", "7", "0.5", "0.5"}, "terrain:seed=%1,depth=%2,roughness=%3,height=%4"},
      {"mountain", "a triangle subdivided, midpoints raised", {"seed", "depth", "roughness", "height"},
       {"1", "6", "0.5", "0.5"}, "mountain:seed=%1,depth=%2,roughness=%3,height=%4"},
      {"arm", "a robot arm whose joints are hierarchy nodes (degrees)", {"turn", "shoulder", "elbow", "wrist", "slices"},
       {"0", "30", "-45", "20", "16"}, "arm:turn=%1,shoulder=%2,elbow=%3,wrist=%4,slices=%5"},
  };
  return kinds;
}

GeneratorDialog::GeneratorDialog(QWidget* parent) : QDialog(parent) {
  setObjectName("generatorDialog");
  setWindowTitle("New from generator");
  auto* column = new QVBoxLayout(this);
  kind_ = new QComboBox(this);
  kind_->setObjectName("generatorKind");
  for (const GeneratorKind& k : generatorKinds()) kind_->addItem(k.name);
  column->addWidget(kind_);
  what_ = new QLabel(this);
  what_->setWordWrap(true);
  column->addWidget(what_);
  form_ = new QFormLayout;
  column->addLayout(form_);
  spec_ = new QLineEdit(this);
  spec_->setObjectName("generatorSpec");
  spec_->setReadOnly(true);
  spec_->setToolTip("What the window loads, and what the command line names (docs/primitives.md)");
  column->addWidget(spec_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  column->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(kind_, &QComboBox::currentIndexChanged, this, &GeneratorDialog::showKind);
  showKind(0);
}

void GeneratorDialog::choose(const QString& name) {
  const int index = kind_->findText(name);
  if (index < 0) return;
  if (index == kind_->currentIndex()) showKind(index);
  else kind_->setCurrentIndex(index);
}

void GeneratorDialog::showKind(int index) {
  while (form_->rowCount() > 0) form_->removeRow(0);
  fields_.clear();
  const GeneratorKind& k = generatorKinds()[std::size_t(std::max(0, index))];
  what_->setText(k.what);
  for (int i = 0; i < k.parameters.size(); ++i) {
    auto* field = new QLineEdit(k.defaults[i], this);
    field->setObjectName("generator-" + k.parameters[i]);
    connect(field, &QLineEdit::textChanged, this, &GeneratorDialog::updateSpec);
    form_->addRow(k.parameters[i], field);
    fields_.push_back(field);
  }
  updateSpec();
}

void GeneratorDialog::updateSpec() { spec_->setText(spec()); }

QString GeneratorDialog::spec() const {
  QString s = generatorKinds()[std::size_t(std::max(0, kind_->currentIndex()))].pattern;
  for (QLineEdit* f : fields_) s = s.arg(f->text().trimmed());
  return s;
}

}  // namespace zbuf::viewer
