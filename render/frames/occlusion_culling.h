#pragma once
// Conservative occlusion culling of spheres on the CPU, before they are sent to OpenGL.
//
// Why. A sphere impostor writes its depth (gl_FragDepth), which turns off llvmpipe's early depth test,
// so every covered pixel of every sphere is shaded, hidden or not; sorting front to back, even with a
// conservative-depth declaration (layout(depth_greater)), changed nothing measurable. In the benchmark
// scene (40 000 spheres in a bed 20 spheres deep seen from the side; README.md in this directory)
// culling leaves about a fifth of the spheres to draw and about doubles the frame rate, for a fraction
// of the frame's time (figures: docs/performance.md, "Design decisions").
//
// How. Spheres are visited nearest first (by z − r). The image is divided into 2 × 2-pixel tiles; each
// tile remembers the smallest far bound (z + r) of a sphere that certainly covers all its pixel centres.
// A sphere is hidden when every tile under its outline is covered by spheres whose far bound is nearer
// than its own near bound (z − r); otherwise it is drawn and marks the tiles it covers.
//
// Why it is exact (the image is the same, byte for byte, as without culling — a test checks it):
// - "covers": a ray through image point p makes an angle θ with the ray to the sphere centre c, with
//   sin θ ≤ |p − p_c| / f in pixels (p is at least f from the eye, and the distance from such a point
//   to the other ray is at least f sin θ). A disc of radius 0.97 f r/d around the projected centre p_c
//   therefore only holds rays with sin θ < r/d = sin α: all of them hit the sphere (d = |c|). A tile
//   counts as covered if its four corner pixel centres lie in that disc.
// - "under its outline": the tiles that meet a disc holding the outline ellipse (its centre, and its
//   semi-major axis plus one pixel; formulas in occlusion_culling.cpp).
// - Depths: every point of a sphere lies within [z − r, z + r] of camera depth. The hidden test keeps a
//   relative margin of 1e-5 so that 24-bit depth quantisation and float rounding on the GPU cannot turn
//   a strict "nearer" into a tie that a draw-order rule would decide.
// Meshes are neither occluders nor culled.
#include <cstdint>
#include <vector>

#include "render/camera/camera.h"

namespace rasp {

/// hidden[i] = 1 if sphere i (centre in the CAMERA frame [m], radius [m]) is certainly invisible behind
/// the spheres nearer than it, or entirely outside the image. Spheres not wholly in front of the camera
/// (z ≤ r), whose outline reaches close to 90° off axis, or of non-positive radius are reported visible
/// and are not occluders (the renderer draws or skips them by its own rules).
std::vector<uint8_t> findHiddenSpheres(const PinholeCamera& camera, const std::vector<Vec3>& centersCam,
                                       const std::vector<double>& radii);

}  // namespace rasp
