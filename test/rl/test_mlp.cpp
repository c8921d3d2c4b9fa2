// MLP layers and backward pass against finite differences (double), float GEMM kernels
// against a double reference, for every transpose combination and both ISAs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "treward/rl/gemm.h"
#include "treward/rl/mlp.h"
#include "treward/rl/lane_pair.h"

using namespace treward::rl;

namespace {

std::vector<double> randomVec(std::size_t n, std::mt19937_64& rng, double scale = 1.0) {
  std::normal_distribution<double> nd(0.0, scale);
  std::vector<double> v(n);
  for (auto& x : v) x = nd(rng);
  return v;
}

// Loss = sum(c .* out) for a fixed random c: dLoss/dout = c.
double mlpLoss(const MlpShape& shape, const std::vector<double>& p, int rows,
               const std::vector<double>& x, int ldx, const std::vector<double>& c) {
  MlpActivations<double> acts;
  mlpForward(shape, p.data(), rows, x.data(), ldx, acts);
  const RowMat<double>& out = acts.act.back();
  double s = 0;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < shape.outputDim(); ++j) s += c[i * shape.outputDim() + j] * out(i, j);
  return s;
}

}  // namespace

TEST(MlpShape, OffsetsAndCounts) {
  const MlpShape s({3, 5, 4, 2});
  EXPECT_EQ(s.layers(), 3);
  EXPECT_EQ(s.paramCount(), 3u * 5 + 5 + 5 * 4 + 4 + 4 * 2 + 2);
  EXPECT_EQ(s.weightOffset(0), 0u);
  EXPECT_EQ(s.biasOffset(0), 15u);
  EXPECT_EQ(s.weightOffset(1), 20u);
  EXPECT_EQ(s.layerEnd(2), s.paramCount());
  EXPECT_THROW(MlpShape({3}), std::invalid_argument);
  EXPECT_THROW(MlpShape({3, 0, 2}), std::invalid_argument);
}

TEST(MlpShape, InitIsPyTorchUniform) {
  const MlpShape s({16, 64, 1});
  std::vector<double> p(s.paramCount());
  std::mt19937_64 rng(3);
  s.initParams(p.data(), rng);
  double max0 = 0, max1 = 0;
  for (std::size_t i = 0; i < s.layerEnd(0); ++i) max0 = std::max(max0, std::abs(p[i]));
  for (std::size_t i = s.layerEnd(0); i < s.paramCount(); ++i)
    max1 = std::max(max1, std::abs(p[i]));
  EXPECT_LE(max0, 1.0 / std::sqrt(16.0));
  EXPECT_GT(max0, 0.9 / std::sqrt(16.0));  // 1088 draws: the range is actually used
  EXPECT_LE(max1, 1.0 / std::sqrt(64.0));
}

TEST(Mlp, ForwardMatchesHandComputation) {
  // 2 -> 2 (ReLU) -> 1
  const MlpShape s({2, 2, 1});
  // W1 = [[1, -1], [2, 0.5]] (in x out), b1 = [0.5, -3]; W2 = [[2], [-1]], b2 = [0.25]
  const std::vector<double> p{1, -1, 2, 0.5, 0.5, -3, 2, -1, 0.25};
  const std::vector<double> x{1.0, 2.0, -1.0, 0.5};  // two samples
  MlpActivations<double> acts;
  mlpForward(s, p.data(), 2, x.data(), 2, acts);
  // sample 0: h = relu([1+4+0.5, -1+1-3]) = [5.5, 0]; out = 11 + 0.25
  // sample 1: h = relu([-1+1+0.5, 1+0.25-3]) = [0.5, 0]; out = 1 + 0.25
  EXPECT_DOUBLE_EQ(acts.act[0](0, 0), 5.5);
  EXPECT_DOUBLE_EQ(acts.act[0](0, 1), 0.0);
  EXPECT_DOUBLE_EQ(acts.act[1](0, 0), 11.25);
  EXPECT_DOUBLE_EQ(acts.act[1](1, 0), 1.25);
}

TEST(Mlp, BackwardMatchesFiniteDifferences) {
  std::mt19937_64 rng(11);
  const MlpShape s({5, 7, 6, 3});
  std::vector<double> p(s.paramCount());
  s.initParams(p.data(), rng);
  for (auto& v : p) v *= 2.0;   // make the ReLUs switch on a good fraction of units
  const int rows = 9, ldx = 8;  // input is the first 5 columns of a wider matrix
  const std::vector<double> x = randomVec(rows * ldx, rng);
  const std::vector<double> c = randomVec(rows * 3, rng);
  MlpActivations<double> acts;
  mlpForward(s, p.data(), rows, x.data(), ldx, acts);
  MlpBackwardScratch<double> scratch;
  std::vector<double> grad(p.size());
  std::vector<double> dx(rows * 5, 0.0);
  mlpBackward(s, p.data(), rows, x.data(), ldx, acts, c.data(), 3, scratch, grad.data(), dx.data(),
              5, 0, 5);
  const double h = 1e-6;
  int active = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::vector<double> pp = p, pm = p;
    pp[i] += h;
    pm[i] -= h;
    const double fd = (mlpLoss(s, pp, rows, x, ldx, c) - mlpLoss(s, pm, rows, x, ldx, c)) / (2 * h);
    EXPECT_NEAR(grad[i], fd, 1e-7 + 1e-6 * std::abs(fd)) << "parameter " << i;
    if (std::abs(grad[i]) > 1e-9) ++active;
  }
  EXPECT_GT(active, static_cast<int>(p.size()) / 2);  // the check is not vacuous
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < 5; ++j) {
      std::vector<double> xp = x, xm = x;
      xp[r * ldx + j] += h;
      xm[r * ldx + j] -= h;
      const double fd =
          (mlpLoss(s, p, rows, xp, ldx, c) - mlpLoss(s, p, rows, xm, ldx, c)) / (2 * h);
      EXPECT_NEAR(dx[r * 5 + j], fd, 1e-7 + 1e-6 * std::abs(fd)) << "input " << r << "," << j;
    }
}

TEST(Mlp, BackwardInputColumnSubset) {
  // dX restricted to columns [2, 4) equals those columns of the full dX.
  std::mt19937_64 rng(5);
  const MlpShape s({6, 8, 1});
  std::vector<double> p(s.paramCount());
  s.initParams(p.data(), rng);
  const int rows = 4;
  const std::vector<double> x = randomVec(rows * 6, rng), c = randomVec(rows, rng);
  MlpActivations<double> acts;
  mlpForward(s, p.data(), rows, x.data(), 6, acts);
  MlpBackwardScratch<double> scratch;
  std::vector<double> full(rows * 6), part(rows * 2);
  mlpBackward(s, p.data(), rows, x.data(), 6, acts, c.data(), 1, scratch,
              static_cast<double*>(nullptr), full.data(), 6, 0, 6);
  mlpBackward(s, p.data(), rows, x.data(), 6, acts, c.data(), 1, scratch,
              static_cast<double*>(nullptr), part.data(), 2, 2, 2);
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < 2; ++j) EXPECT_DOUBLE_EQ(part[r * 2 + j], full[r * 6 + 2 + j]);
}

TEST(Mlp, FloatMatchesDouble) {
  std::mt19937_64 rng(9);
  const MlpShape s({17, 64, 64, 12});
  std::vector<double> pd(s.paramCount());
  s.initParams(pd.data(), rng);
  std::vector<float> pf(pd.begin(), pd.end());
  const int rows = 33;
  const std::vector<double> xd = randomVec(rows * 17, rng), cd = randomVec(rows * 12, rng);
  std::vector<float> xf(xd.begin(), xd.end()), cf(cd.begin(), cd.end());
  MlpActivations<double> ad;
  MlpActivations<float> af;
  mlpForward(s, pd.data(), rows, xd.data(), 17, ad);
  mlpForward(s, pf.data(), rows, xf.data(), 17, af);
  MlpBackwardScratch<double> sd;
  MlpBackwardScratch<float> sf;
  std::vector<double> gd(pd.size());
  std::vector<float> gf(pd.size());
  mlpBackward(s, pd.data(), rows, xd.data(), 17, ad, cd.data(), 12, sd, gd.data());
  mlpBackward(s, pf.data(), rows, xf.data(), 17, af, cf.data(), 12, sf, gf.data());
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < 12; ++j) EXPECT_NEAR(af.act.back()(i, j), ad.act.back()(i, j), 1e-4);
  for (std::size_t i = 0; i < gd.size(); ++i)
    EXPECT_NEAR(gf[i], gd[i], 1e-3 + 1e-4 * std::abs(gd[i]));
}

namespace {
void checkGemm(gemm::Isa isa) {
  gemm::setActive(isa);
  std::mt19937_64 rng(21);
  const int shapes[][3] = {{37, 19, 23}, {256, 256, 256}, {5, 1, 300},   {1, 40, 17},
                           {64, 70, 1},  {3, 3, 3},       {128, 12, 256}};
  for (const auto& sh : shapes) {
    const int m = sh[0], n = sh[1], k = sh[2];
    for (int ta = 0; ta < 2; ++ta)
      for (int tb = 0; tb < 2; ++tb)
        for (int acc = 0; acc < 2; ++acc) {
          const int lda = (ta ? m : k) + 3, ldb = (tb ? k : n) + 2, ldc = n + 5;
          const int arows = ta ? k : m, brows = tb ? n : k;
          const std::vector<double> A = randomVec(arows * lda, rng),
                                    B = randomVec(brows * ldb, rng);
          const std::vector<double> C0 = randomVec(m * ldc, rng);
          std::vector<float> af(A.begin(), A.end()), bf(B.begin(), B.end()),
              cf(C0.begin(), C0.end());
          gemm::matmul(m, n, k, af.data(), lda, ta, bf.data(), ldb, tb, cf.data(), ldc, acc);
          double max_err = 0;
          for (int i = 0; i < m; ++i)
            for (int j = 0; j < n; ++j) {
              double ref = acc ? static_cast<double>(static_cast<float>(C0[i * ldc + j])) : 0.0;
              for (int l = 0; l < k; ++l) {
                const double a = static_cast<float>(ta ? A[l * lda + i] : A[i * lda + l]);
                const double b = static_cast<float>(tb ? B[j * ldb + l] : B[l * ldb + j]);
                ref += a * b;
              }
              max_err = std::max(max_err, std::abs(ref - cf[i * ldc + j]) / std::sqrt(k + 1.0));
            }
          EXPECT_LT(max_err, 2e-5) << gemm::name(isa) << " m=" << m << " n=" << n << " k=" << k
                                   << " ta=" << ta << " tb=" << tb << " acc=" << acc;
          // padding columns of C are untouched
          for (int i = 0; i < m; ++i)
            for (int j = n; j < ldc; ++j)
              EXPECT_EQ(cf[i * ldc + j], static_cast<float>(C0[i * ldc + j]));
        }
  }
}
}  // namespace

TEST(Gemm, Avx2MatchesReference) {
  const gemm::Isa before = gemm::active();
  checkGemm(gemm::Isa::Avx2);
  gemm::setActive(before);
}

TEST(Gemm, Avx512MatchesReferenceOrIsRefused) {
  const gemm::Isa before = gemm::active();
  if (gemm::avx512Available()) {
    checkGemm(gemm::Isa::Avx512);
  } else {
    // Without AVX-512 the dispatcher must never pick it, and forcing it must fail loudly.
    EXPECT_EQ(before, gemm::Isa::Avx2);
    EXPECT_THROW(gemm::setActive(gemm::Isa::Avx512), std::runtime_error);
  }
  gemm::setActive(before);
}

TEST(LanePair, RunsBothLanesAndPropagatesErrors) {
  for (int threads : {1, 2}) {
    LanePair lanes(threads);
    EXPECT_EQ(lanes.threads(), threads);
    std::vector<int> a(1000, 0), b(1000, 0);
    for (int r = 0; r < 2000; ++r) {
      lanes.run([&] { ++a[r % 1000]; }, [&] { ++b[r % 1000]; });
    }
    for (int i = 0; i < 1000; ++i) {
      ASSERT_EQ(a[i], 2);
      ASSERT_EQ(b[i], 2);
    }
    EXPECT_THROW(lanes.run([] {}, [] { throw std::runtime_error("lane 1"); }), std::runtime_error);
    EXPECT_THROW(lanes.run([] { throw std::runtime_error("lane 0"); }, [] {}), std::runtime_error);
    int after = 0;
    lanes.run([&] { ++after; }, [&] { ++after; });  // still usable after an exception
    EXPECT_EQ(after, 2);
  }
}
