// Stage: render. See software_renderer.h.
#include "renderer/render/software_renderer.h"

#include <algorithm>
#include <thread>

#include "renderer/pipeline/frustum_rule.h"
#include "renderer/render/pass_kernel.h"

namespace zbuf {

SoftwareRenderer::SoftwareRenderer(int threads) {
  const int n = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
  if (n > 1) {
    pool_ = std::make_unique<WorkerPool>(n);
    scratch_.pool = pool_.get();
  }
}

Counts SoftwareRenderer::renderPass(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                                    const RenderJob& job, const std::vector<std::uint8_t>* discard) {
  return passKernel().run(*passSoup(job, soup), colors, job, discard, fb_, scratch_);
}

const Counts& SoftwareRenderer::redraw(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                                       const RenderJob& job) {
  return redraw(soup, colors, std::span<const RenderJob>(&job, 1));
}

const Counts& SoftwareRenderer::redraw(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                                       std::span<const RenderJob> passes, const PassObserver& observer) {
  counts_ = Counts{};
  passCounts_.clear();
  meanDepth_.clear();
  if (passes.size() == 1) {
    counts_ = renderPass(soup, colors, passes[0], nullptr);
    passCounts_.push_back(counts_);
    passKernel().toRgb8(fb_, rgb_);
    if (observer) observer(1, passResult(counts_));
    if (progress_) progress_(1, 1);
    return counts_;
  }
  const std::vector<std::uint8_t> discard = outsideInAnyPass(soup, passes);
  accumulator_.reset(passes[0].width, passes[0].height);
  for (std::size_t k = 0; k < passes.size(); ++k) {
    const Counts c = renderPass(soup, colors, passes[k], &discard);
    passCounts_.push_back(c);
    counts_ += c;
    passKernel().toRgb8(fb_, passRgb_);
    accumulator_.add(passRgb_, fb_.depthAsFloat());
    if (observer) observer(int(k + 1), passResult(c));
    if (progress_) progress_(int(k + 1), int(passes.size()));
  }
  accumulator_.resolve(rgb_, meanDepth_);
  return counts_;
}

std::vector<float> SoftwareRenderer::depth() const {
  return passCounts_.size() > 1 ? meanDepth_ : fb_.depthAsFloat();
}

RenderResult SoftwareRenderer::result() const {
  if (passCounts_.size() <= 1) return passResult(counts_);
  // Several passes: the averaged picture and mean depth, no integer depth.
  RenderResult r = passResult(counts_);
  r.rgb = rgb_;
  r.depth = meanDepth_;
  r.depthZ24.clear();
  r.passCounts = passCounts_;
  return r;
}

RenderResult SoftwareRenderer::passResult(const Counts& counts) const {
  RenderResult r;
  r.width = fb_.width;
  r.height = fb_.height;
  r.depthFormat = fb_.depthFormat;
  passKernel().toRgb8(fb_, r.rgb);
  r.depth = fb_.depthAsFloat();
  r.depthZ24 = fb_.depthZ24;
  r.counts = counts;
  r.passCounts = {counts};
  r.renderer = "zbuf";
  return r;
}

RenderResult renderSoftware(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job) {
  SoftwareRenderer renderer(1);
  renderer.redraw(soup, colors, job);
  return renderer.result();
}

RenderResult renderSoftware(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                            std::span<const RenderJob> passes) {
  SoftwareRenderer renderer(1);
  renderer.redraw(soup, colors, passes);
  return renderer.result();
}

}  // namespace zbuf
