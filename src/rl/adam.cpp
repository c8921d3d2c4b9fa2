#include "treward/rl/adam.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#if defined(__GNUC__) && !defined(__clang__)
// __m256 & co. as template arguments of Eigen's packet traits (harmless here).
#pragma GCC diagnostic ignored "-Wignored-attributes"
#endif

namespace treward::rl {

namespace {
// Correctly rounded square root of a packet (Eigen's psqrt may use a fast approximation).
template <class P>
P exactSqrt(const P& x) {
#if defined(__AVX__)
  if constexpr (std::is_same_v<P, __m256>) {
    return _mm256_sqrt_ps(x);
  } else if constexpr (std::is_same_v<P, __m256d>) {
    return _mm256_sqrt_pd(x);
  }
#endif
#if defined(__SSE2__)
  if constexpr (std::is_same_v<P, __m128>) {
    return _mm_sqrt_ps(x);
  } else if constexpr (std::is_same_v<P, __m128d>) {
    return _mm_sqrt_pd(x);
  }
#endif
  return Eigen::internal::psqrt(x);
}
}  // namespace

template <class S>
Adam<S>::Adam(std::size_t n, double lr, double beta1, double beta2, double eps)
    : m_(n, S(0)), v_(n, S(0)), beta1_(beta1), beta2_(beta2), eps_(eps) {
  setLr(lr);
  if (!(beta1 >= 0 && beta1 < 1) || !(beta2 >= 0 && beta2 < 1))
    throw std::invalid_argument("Adam: betas must be in [0, 1), got " + std::to_string(beta1) +
                                ", " + std::to_string(beta2));
  if (!(eps >= 0)) throw std::invalid_argument("Adam: eps must be >= 0");
}

template <class S>
void Adam<S>::setLr(double lr) {
  if (!(lr > 0) || !std::isfinite(lr))
    throw std::invalid_argument("Adam: learning rate must be > 0, got " + std::to_string(lr));
  lr_ = lr;
}

template <class S>
void Adam<S>::beginStep() {
  ++t_;
  const double bc1 = 1.0 - std::pow(beta1_, static_cast<double>(t_));
  const double bc2 = 1.0 - std::pow(beta2_, static_cast<double>(t_));
  step_size_ = static_cast<S>(lr_ / bc1);
  bc2_sqrt_ = static_cast<S>(std::sqrt(bc2));
}

template <class S>
void Adam<S>::apply(S* params, const S* grads, std::size_t begin, std::size_t end) {
  // Explicit SIMD with Eigen's packet primitives (SSE/AVX/NEON as compiled). The tail of a range
  // goes through the very same vector code on a padded copy, so every element sees the same
  // instruction sequence and the result does not depend on how the range is split (threads).
  using namespace Eigen::internal;
  using P = typename packet_traits<S>::type;
  constexpr int W = unpacket_traits<P>::size;
  const P b1 = pset1<P>(static_cast<S>(beta1_)), b2 = pset1<P>(static_cast<S>(beta2_));
  const P c1 = pset1<P>(static_cast<S>(1.0 - beta1_)), c2 = pset1<P>(static_cast<S>(1.0 - beta2_));
  const P eps = pset1<P>(static_cast<S>(eps_)), step = pset1<P>(step_size_);
  const P bc2 = pset1<P>(bc2_sqrt_);
  auto kernel = [&](S* p, const S* g, S* m, S* v) {
    const P gg = ploadu<P>(g);
    const P mm = padd(pmul(b1, ploadu<P>(m)), pmul(c1, gg));
    const P vv = padd(pmul(b2, ploadu<P>(v)), pmul(c2, pmul(gg, gg)));
    pstoreu(m, mm);
    pstoreu(v, vv);
    const P denom = padd(pdiv(exactSqrt(vv), bc2), eps);
    pstoreu(p, psub(ploadu<P>(p), pmul(step, pdiv(mm, denom))));
  };
  std::size_t i = begin;
  for (; i + W <= end; i += W) kernel(params + i, grads + i, m_.data() + i, v_.data() + i);
  if (i < end) {
    const std::size_t k = end - i;
    S p[W] = {}, g[W] = {}, m[W] = {}, v[W] = {};
    std::copy_n(params + i, k, p);
    std::copy_n(grads + i, k, g);
    std::copy_n(m_.data() + i, k, m);
    std::copy_n(v_.data() + i, k, v);
    kernel(p, g, m, v);
    std::copy_n(p, k, params + i);
    std::copy_n(m, k, m_.data() + i);
    std::copy_n(v, k, v_.data() + i);
  }
}

template <class S>
void Adam<S>::step(S* params, const S* grads) {
  beginStep();
  apply(params, grads, 0, m_.size());
}

template class Adam<float>;
template class Adam<double>;

}  // namespace treward::rl
