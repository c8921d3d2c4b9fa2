#include "treward/rl/normal.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace treward::rl {

void fillNormal(std::mt19937_64& rng, float* out, std::size_t n) {
  constexpr std::size_t kChunk = 256;  // pairs per chunk
  alignas(64) float u1[kChunk], u2[kChunk];
  const std::size_t pairs = (n + 1) / 2;
  std::size_t done = 0;  // pairs done
  while (done < pairs) {
    const std::size_t k = std::min(kChunk, pairs - done);
    for (std::size_t i = 0; i < k; ++i) {
      const std::uint64_t x = rng();
      // Two 24-bit uniforms: u1 in (0, 1] (log is finite), u2 in [0, 1).
      u1[i] = static_cast<float>((x >> 40) + 1) * 0x1p-24f;
      u2[i] = static_cast<float>((x >> 16) & 0xFFFFFFu) * 0x1p-24f;
    }
    Eigen::Map<Eigen::ArrayXf> a(u1, static_cast<Eigen::Index>(k));
    Eigen::Map<Eigen::ArrayXf> b(u2, static_cast<Eigen::Index>(k));
    a = (a.log() * -2.0f).sqrt();     // radius
    b = b * 6.28318530717958647692f;  // angle
    alignas(64) float z[2 * kChunk];
    Eigen::Map<Eigen::Array<float, 2, Eigen::Dynamic>> zz(z, 2, static_cast<Eigen::Index>(k));
    zz.row(0) = (a * b.cos()).transpose();
    zz.row(1) = (a * b.sin()).transpose();
    const std::size_t left = n - 2 * done;  // samples still to write
    std::copy(z, z + std::min(left, 2 * k), out + 2 * done);
    done += k;
  }
}

void fillNormal(std::mt19937_64& rng, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 2) {
    const double u1 = static_cast<double>((rng() >> 11) + 1) * 0x1p-53;
    const double u2 = static_cast<double>(rng() >> 11) * 0x1p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double t = 6.283185307179586476925 * u2;
    out[i] = r * std::cos(t);
    if (i + 1 < n) out[i + 1] = r * std::sin(t);
  }
}

}  // namespace treward::rl
