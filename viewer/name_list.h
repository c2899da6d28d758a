// The viewer's combo boxes list an enum's names from its table (renderer/math/name_table.h),
// in the table's order, so that a box offers exactly what the command line accepts.
#pragma once

#include <QString>
#include <QStringList>

namespace zbuf::viewer {

template <class Table>
QStringList namesOf(const Table& table) {
  QStringList out;
  for (const auto& entry : table.entries) out << QString::fromUtf8(entry.name.data(), qsizetype(entry.name.size()));
  return out;
}

}  // namespace zbuf::viewer
