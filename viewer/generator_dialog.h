// View > New from generator: a dialog for every scene generator (renderer/scene/generators.h,
// docs/primitives.md, docs/hierarchy.md), its parameters as fields with their defaults, and
// the spec they make, which is what the window loads and what "Copy command line" names.
#pragma once

#include <vector>

#include <QComboBox>
#include <QDialog>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QString>
#include <QStringList>

namespace zbuf::viewer {

struct GeneratorKind {
  QString name;                 // "torus"
  QString what;                 // a line on what it makes
  QStringList parameters;       // "R", "r", "slices", "stacks"
  QStringList defaults;         // one per parameter
  QString pattern;              // the spec with %1, %2, ... for the parameters
};

// Every generator the scene loader knows, in the order the dialog lists them.
const std::vector<GeneratorKind>& generatorKinds();

class GeneratorDialog : public QDialog {
  Q_OBJECT
 public:
  explicit GeneratorDialog(QWidget* parent = nullptr);
  // The spec the fields make now ("torus:1,0.3,32x16").
  QString spec() const;
  // Chooses a generator by name (as the box does), its fields back at their defaults.
  void choose(const QString& name);

 private:
  void showKind(int index);
  void updateSpec();

  QComboBox* kind_ = nullptr;
  QFormLayout* form_ = nullptr;
  std::vector<QLineEdit*> fields_;
  QLineEdit* spec_ = nullptr;
  QLabel* what_ = nullptr;
};

}  // namespace zbuf::viewer
