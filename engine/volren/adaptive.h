// Image-space adaptive rendering (thesis §3.5.1, after Whitted / [42, 38]).
//
// The image is covered by squares of `initial_size` pixels whose corners are pixel centres on
// the lattice 0, S, 2S, ... (plus the last row/column W-1 / H-1, so the right/bottom squares
// may be narrower). Rays are cast at the corners. If the corner colours "vary by more than
// epsilon" the square is divided into four (split at the integer midpoints; a square one pixel
// wide splits in the other direction only) and the new corners are cast; otherwise the
// remaining pixels of the square are bilinearly interpolated from its four corners. Recursion
// stops when the corners agree or the square is one pixel (all its pixels are corners).
//
// Tolerance norm: the largest channel range over the four corners,
//   diff = max over c in {R, G, B, A} of (max_corner c - min_corner c),
// and a square is subdivided when diff > epsilon. epsilon = 0.0275 is the thesis' "7 intensity
// values out of 256". epsilon <= 0 subdivides every square (the tolerance statement "correct
// to epsilon" is then exact), so every pixel is traced and the image equals render() byte for
// byte; with epsilon > 0 equal corners never subdivide, even if the interior holds a feature
// the corners miss (the method's known weakness).
//
// Ownership of pixels: squares are half-open [x0, x1) x [y0, y1) (closed on the image's last
// row/column), so they partition the image and each pixel is written by exactly one leaf
// square; traced pixels always keep their traced colour. Along an edge shared by a large leaf
// and a subdivided neighbour the large leaf's interpolation is used (T-junction cracks of the
// thesis' method are therefore possible, within epsilon-ish of the traced values).
//
// Every ray is cast once: corners shared between squares (including across top-level
// squares) are deduplicated per refinement level. Refinement is level-synchronous: all
// squares of a level are tested in parallel (TBB), the new corners are collected in square
// order and cast in parallel, so the image and every counter are identical for any thread
// count.
//
// The per-pixel ray is a re-implementation of raycast.cpp's pixel evaluation (same clipping,
// samplers, pre-classification through classifyVoxels / TransferLut, the same compositing of
// levoy_f2b, levoy_b2f, unshaded, depth_cue, mip, depth_mip, sabella and the X-ray rules) with
// the same floating-point operation order, because raycast.h exposes only whole-image
// render(). X-ray models: with a fixed xray_scale > 0 as render(); without one (render()'s
// default normalises by the image's largest integral, which an adaptive render does not know in
// advance) the raw integrals are traced, the tolerance test compares greys scaled by 1 / the
// largest integral of the initial lattice's corners, and at the end every traced pixel is
// normalised by the largest traced integral (and inverted with xray_invert) before the
// interpolation pass; with epsilon <= 0 this equals render() byte for byte. The depth
// channel (mip/depth_mip) is interpolated bilinearly when the four corner depths are finite,
// else set to +inf; it does not enter the tolerance test.
#pragma once

#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/image.h"
#include "core/volume.h"
#include "volren/raycast.h"
#include "volren/transfer.h"

namespace voxlab::volren {

struct AdaptiveOptions {
  int initial_size = 16;    ///< edge of the initial squares in pixels (>= 1)
  double epsilon = 0.0275;  ///< tolerance on the largest corner channel range; <= 0: trace all
};

struct AdaptiveStats {
  uint64_t rays_traced = 0;           ///< unique rays cast (== render.rays)
  uint64_t pixels = 0;                ///< W * H
  uint64_t pixels_interpolated = 0;   ///< pixels - rays_traced
  uint64_t squares = 0;               ///< squares tested (all levels)
  uint64_t squares_subdivided = 0;    ///< squares split into smaller ones
  uint64_t squares_interpolated = 0;  ///< leaf squares whose non-traced pixels were interpolated
  int levels = 0;                     ///< refinement levels processed (1 = only initial squares)
  RenderStats render;                 ///< counters of the traced rays (seconds: whole call)
  double seconds = 0;                 ///< wall time of the call
};

/// @brief Adaptive rendering (§3.5.1) of `vol` with the ray caster's model `opt`.
/// Optionally returns the mask of traced pixels (1 traced, 0 interpolated; W*H, row-major).
/// @throws InputError for bad options (initial_size < 1, and
/// everything render() rejects)
Image renderAdaptive(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
                     const AdaptiveOptions& aopt = {}, AdaptiveStats* stats = nullptr,
                     std::vector<uint8_t>* traced_mask = nullptr);

}  // namespace voxlab::volren
