// The counts, the comparison and the pixel inspector. See inspector_panel.h.
#include "viewer/inspector_panel.h"

#include <algorithm>
#include <cmath>

#include <QVBoxLayout>

#include "harness/compare.h"
#include "renderer/framebuffer/framebuffer.h"
#include "renderer/scene/triangle_colors.h"

namespace zbuf::viewer {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

const char* explainClass(PixelClass c) {
  switch (c) {
    case PixelClass::Match: return "the same in both";
    case PixelClass::Edge: return "edge: the centre is within 2/256 pixel of an edge, so either answer is right";
    case PixelClass::Tie: return "depth tie: both triangles cover the centre at depths within the tolerance";
    case PixelClass::Missing: return "missing: OpenGL drew a triangle, zbuf drew background (a real error)";
    case PixelClass::Extra: return "extra: zbuf drew a triangle, OpenGL drew background (a real error)";
    case PixelClass::Wrong: return "wrong: the two drew different triangles (a real error)";
    case PixelClass::Depth: return "depth: the same triangle at depths beyond the tolerance";
    case PixelClass::Gap: return "gap: inside two triangles that share an edge, and drawn by neither";
  }
  return "";
}

}  // namespace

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

void InspectorPanel::showFrame(const Frame& f) {
  const Counts& c = f.result.counts;
  counts_->setText(QString("Triangles%1: %2 input, %3 degenerate, %4 outside, %5 back-facing, %6 edge-on, "
                           "%7 rasterized%10. Fragments: %8 tested, %9 written.")
                       .arg(f.request.samples > 1 ? QString(" (summed over %1 passes)").arg(f.request.samples) : QString())
                       .arg(c.input)
                       .arg(c.degenerate3d)
                       .arg(c.outside)
                       .arg(c.backfacing)
                       .arg(c.degenerate2d)
                       .arg(c.rasterized)
                       .arg(c.fragmentsTested)
                       .arg(c.fragmentsWritten)
                       .arg(f.request.frustumMode == FrustumMode::Clip
                                ? QString(" (%1 clipped into %2 pieces)").arg(c.clipped).arg(c.pieces)
                                : QString()));
  if (f.comparison) {
    const RenderResult& theirs = f.comparison->theirs;
    const Comparison& cf = f.comparison->comparison;
    comparison_->setText(QString("OpenGL: %1\n%2 of %3 pixels match; %4 edge, %5 tie, %6 real (missing %7, "
                                    "extra %8, wrong %9, depth %10); %11: %12")
                                .arg(q(theirs.renderer))
                                .arg(cf.matching)
                                .arg(cf.pixels)
                                .arg(cf.edge)
                                .arg(cf.tie)
                                .arg(cf.realErrors())
                                .arg(cf.missing)
                                .arg(cf.extra)
                                .arg(cf.wrong)
                                .arg(cf.depth)
                                .arg(cf.passed ? "PASS" : "FAIL")
                                .arg(q(cf.verdict)));
  } else {
    comparison_->clear();
  }
}

bool InspectorPanel::showPixel(const Frame& f, int x, int y) {
  if (f.result.rgb.empty()) return false;
  const int w = f.result.width, h = f.result.height;
  if (x < 0 || y < 0 || x >= w || y >= h) return false;
  const std::size_t k = std::size_t(y) * std::size_t(w) + std::size_t(x);
  auto rgbAt = [k](const std::vector<std::uint8_t>& rgb) {
    return std::uint32_t(rgb[3 * k]) << 16 | std::uint32_t(rgb[3 * k + 1]) << 8 | rgb[3 * k + 2];
  };
  QString s = QString("Pixel (%1, %2): column %1, row %2 from the bottom (raster row %3), colour #%4.")
                  .arg(x)
                  .arg(h - 1 - y)
                  .arg(y)
                  .arg(rgbAt(f.result.rgb), 6, 16, QChar('0'));
  const std::uint32_t id = k < f.triangleIds().size() ? f.triangleIds()[k] : 0;
  if (id == 0) {
    s += "\nzbuf: background.";
  } else {
    s += QString("\nzbuf: triangle %1").arg(id - 1);
    if (const auto o = f.request.scene->origins.find(id - 1)) {
      s += QString(", object %1").arg(o->object);
      if (o->objectName) s += " '" + q(*o->objectName) + "'";
      s += o->sphere ? QString(" (a sphere, its triangle %1)").arg(o->triangleInPolygon)
                     : QString(", polygon %1 (its triangle %2)").arg(o->polygon).arg(o->triangleInPolygon);
    }
    s += ".";
  }
  const float z = f.result.depth[k];
  const std::uint32_t z24 = !f.result.depthZ24.empty() ? f.result.depthZ24[k] : toZ24(std::min(z, 1.0f));
  s += QString("\nDepth%1: z24 %2, f32 %3 (window z%4).")
           .arg(f.request.samples > 1 ? QString(" (mean of %1 passes)").arg(f.request.samples) : QString())
           .arg(z24)
           .arg(double(z), 0, 'g', 9)
           .arg(z >= 1 ? ", never written" : "");
  if (f.comparison) {
    const RenderResult& theirs = f.comparison->theirs;
    const std::vector<PixelClass>& classes = f.comparison->comparison.classes;
    const std::uint32_t glColour = rgbAt(theirs.rgb);
    s += QString("\nOpenGL: colour #%1").arg(glColour, 6, 16, QChar('0'));
    if (f.request.samples == 1 && colorsNameTriangles(f.request.colorMode)) {
      const auto t = triangleOfColor(f.request.colorMode, glColour);
      s += t ? QString(", triangle %1").arg(*t) : QString(", background");
    }
    const float gz = theirs.depth[k];
    s += QString(", depth z24 %1, f32 %2.").arg(std::uint32_t(std::lround(double(gz) * kZ24Max))).arg(double(gz), 0, 'g', 9);
    if (k < classes.size()) s += "\nComparison: " + QString(explainClass(classes[k])) + ".";
  }
  pixel_->setText(s);
  return true;
}

}  // namespace zbuf::viewer
