// Stage: view. What each of N accumulation passes varies, N in: the sub-pixel offsets of
// supersampling (contract section 6), the lens points of depth of field and the shutter
// times of motion blur (Haeberli and Akeley 1990, appendix B; docs/blur.md).
// Sub-pixel offsets: the N (pixdx, pixdy) by which pass k shifts the image, in pixels, each
// in (-0.5, 0.5).
//  - N = 1: (0, 0).
//  - N = 2, 3, 4, 8, 15, 24, 66: the jitter tables of the OpenGL Programming Guide (the Red
//    Book's jitter.h, Silicon Graphics 1993), the decimal numbers as printed there.
//  - Any other N: a Hammersley set, pass k at ((k + 0.5) / N - 0.5, vdc(k) + 2^-(m+1) - 0.5),
//    where vdc is the base-2 van der Corput radical inverse and 2^m >= N: stratified in x,
//    low-discrepancy in y, and deterministic.
#pragma once

#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "renderer/math/camera.h"
#include "renderer/view/view.h"

namespace zbuf {

constexpr int kMaxSamples = 256;

// Throws ViewError unless 1 <= n <= kMaxSamples.
std::vector<glm::dvec2> sampleOffsets(int n);

// True when N's offsets come from the Red Book's tables.
bool isJitterTableSize(int n);

// Depth of field: pass k's point on the unit disc, by which the eye moves (times the
// aperture radius). The Halton point (phi_5(k + 1), phi_7(k + 1)), phi_b the base-b radical
// inverse, mapped to the disc by Shirley and Chiu's concentric map (equal areas stay equal):
// low-discrepancy over the lens, and in bases of its own: the sub-pixel offsets' generator is
// base 2 and the shutter's order base 3, so that with --dof and --motion together a pass's
// time does not follow its place on the lens (bases 3 and 5 shared phi_3 with the shutter:
// time and the lens's x correlated at 0.99). N = 1 gives the centre (0, 0): one pass is the
// pinhole picture.
std::vector<glm::dvec2> lensOffsets(int n);

// Motion blur: pass k's time in [0, 1) as a fraction of the shutter interval. The N strata
// midpoints (i + 0.5) / N, each used once (stratified), handed to the passes in the order of
// phi_3(k + 1) so that time does not run in step with the sub-pixel offsets of the same
// pass (the Hammersley offsets grow with k). N = 1 gives 0.5, the middle of the interval.
std::vector<double> shutterTimes(int n);

}  // namespace zbuf
