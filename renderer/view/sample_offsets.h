// Stage: view. The sub-pixel offsets of supersampling (contract section 6): N in, the N
// (pixdx, pixdy) by which pass k shifts the image, in pixels, each in (-0.5, 0.5).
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

}  // namespace zbuf
