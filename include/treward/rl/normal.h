#pragma once
/// @file normal.h
/// @brief Reproducible random numbers for the rl layer (independent of the standard library's
///        distribution implementations, which are not specified bit for bit).
#include <cstddef>
#include <cstdint>
#include <random>

#include "treward/core/random.h"

namespace treward::rl {

/// Uniform index in [0, n) from one 64-bit draw (core::fastIndex).
using core::fastIndex;

/// @brief Fill @p out with @p n standard normal samples (Box-Muller, vectorised). Consumes
///        exactly ceil(n / 2) draws of @p rng, so the stream position is a function of n only.
///        Samples are bounded by |z| < 5.8 (24-bit uniforms).
void fillNormal(std::mt19937_64& rng, float* out, std::size_t n);
/// @brief Double-precision version (53-bit uniforms, one draw per sample pair member;
///        consumes 2 * ceil(n / 2) draws).
void fillNormal(std::mt19937_64& rng, double* out, std::size_t n);

}  // namespace treward::rl
