// The fixed-point path's number formats and the input range its error bound holds for.
//
// Every per-vertex operation of the fixed path is integer arithmetic (int32/int64, no FPU): float
// inputs are converted by decoding their IEEE-754 bits, outputs are encoded the same way. Formats
// (Qm.n = n fractional bits):
//   positions (vertex, positional light xyz/w)       Q.20 in int32
//   unit vectors (VP, half vector, spot direction)   Q.30 in int32
//   eye-space normals                                Q.30 in int64, components clamped to ±2
//   colours, attenuation, sums of light terms        Q.24 in int32/int64
//   attenuation coefficients k0 / k1, k2             Q.32 / Q.48 in int64 (the denominator in Q.32)
//   shininess, spot exponent                         Q.24 in int64
//   logarithms and powers inside x^s                 Q.30 in int64 (table + linear interpolation)
// Reciprocal square roots use a 192-entry table and two Newton steps (relative error < 2^-28).
//
// Within the range below the fixed path stays within 2/255 of the float path on every channel
// (docs/lighting.md gives the measured error). Outside it values saturate instead of wrapping.
#pragma once

#include <cstdint>

namespace gazelight::lighting::fixed {

inline constexpr int kPositionFracBits = 20;
inline constexpr int kUnitFracBits = 30;
inline constexpr int kColorFracBits = 24;

/// |x|, |y|, |z| of eye-space vertex positions and of positional lights' xyz/w.
inline constexpr float kMaxPosition = 512.0f;
/// |component| of every colour: light and material colours, light model ambient, vertex colours.
inline constexpr float kMaxColor = 16.0f;
/// The attenuation factor 1/(k0 + k1·d + k2·d²) may not exceed this (it saturates there).
inline constexpr float kMaxAttenuation = 64.0f;
/// Each attenuation coefficient.
inline constexpr float kMaxAttenuationCoefficient = 1024.0f;
/// |component| of object-space normals entering the normal transform.
inline constexpr float kMaxObjectNormal = 8.0f;
/// Length of eye-space normals when GL_NORMALIZE is off. Longer normals (a scaled modelview without
/// NORMALIZE or RESCALE_NORMAL) still work, with components clamped to ±2, but (n·h)^shininess then
/// grows past kMaxPower, where the fixed path saturates and the float path does not. 1.02^128 < 16.
inline constexpr float kMaxEyeNormalLength = 1.02f;
/// Powers (n·h)^shininess above this (possible only with normals longer than 1) saturate.
inline constexpr float kMaxPower = 16.0f;

}  // namespace gazelight::lighting::fixed
