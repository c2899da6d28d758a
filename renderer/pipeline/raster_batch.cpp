// Stage: pipeline, the hand-over to the raster. See raster_batch.h.
#include "renderer/pipeline/raster_batch.h"

namespace zbuf {

void RasterRecords::grow() { slots_.resize(std::max<std::size_t>(256, 2 * slots_.size())); }

}  // namespace zbuf
