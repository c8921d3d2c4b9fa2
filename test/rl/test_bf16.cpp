// bf16 products (gemm::Precision::Bf16, sac.precision: bf16): the error against fp32 stays
// within bf16's rounding, every layout and accumulation is honoured, a SAC update in bf16 follows
// the fp32 one closely and stays independent of the thread count, and where bf16 cannot run it
// is refused with a message that says why.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "treward/rl/gemm.h"
#include "treward/rl/lane_pair.h"
#include "treward/rl/replay_buffer.h"
#include "treward/rl/sac.h"
#include "treward/rl/sac_core.h"

using namespace treward::rl;
using treward::rl::gemm::Precision;

namespace {

std::vector<float> randomVec(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

// C (m x n, row stride ldc) of op(A) op(B) (+ C0), in double from the fp32 inputs
std::vector<double> reference(int m, int n, int k, const std::vector<float>& a, int lda, bool ta,
                              const std::vector<float>& b, int ldb, bool tb, const std::vector<float>& c0, int ldc,
                              bool acc) {
  std::vector<double> c(static_cast<std::size_t>(m) * ldc);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      double s = acc ? c0[i * ldc + j] : 0.0;
      for (int l = 0; l < k; ++l) s += double(ta ? a[l * lda + i] : a[i * lda + l]) * (tb ? b[j * ldb + l] : b[l * ldb + j]);
      c[i * ldc + j] = s;
    }
  return c;
}

SacConfig config(Precision p, int threads) {
  SacConfig c;
  c.obs_dim = 17;
  c.act_dim = 6;
  c.hidden = {64, 64};
  c.batch_size = 64;
  c.seed = 5;
  c.threads = threads;
  c.precision = p;
  return c;
}

ReplayBuffer buffer(const SacConfig& c, int n) {
  ReplayBuffer b(2000, c.obs_dim, c.act_dim);
  std::mt19937_64 rng(3);
  std::normal_distribution<float> nd;
  std::vector<float> o(c.obs_dim), o2(c.obs_dim), a(c.act_dim);
  for (int i = 0; i < n; ++i) {
    for (auto& x : o) x = nd(rng);
    for (auto& x : o2) x = nd(rng);
    for (auto& x : a) x = std::tanh(nd(rng));
    b.add(o.data(), a.data(), nd(rng), o2.data(), i % 17 == 0);
  }
  return b;
}

}  // namespace

TEST(Bf16, RefusedWhereItCannotRunOrMatchesFp32WithinItsRounding) {
  if (!gemm::bf16Available()) {
    // the refusal names what is missing, and the thread stays at fp32
    try {
      gemm::setThreadPrecision(Precision::Bf16);
      ADD_FAILURE() << "bf16 was accepted without oneDNN or AVX512-BF16";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("bf16 products need"), std::string::npos) << e.what();
    }
    EXPECT_EQ(gemm::threadPrecision(), Precision::Fp32);
    SacConfig c = config(Precision::Bf16, 1);
    EXPECT_THROW(c.validate(), std::invalid_argument);
    GTEST_SKIP() << "bf16 not available here (" << (gemm::detail::bf16Compiled() ? "no AVX512-BF16 on this CPU"
                                                                                  : "built without oneDNN")
                 << "): the refusal was checked, the products were not";
  }
  std::mt19937_64 rng(11);
  const int shapes[][3] = {{256, 256, 256}, {256, 256, 23}, {37, 19, 41}, {256, 12, 256}, {23, 256, 256}, {5, 3, 2}};
  for (const auto& sh : shapes) {
    const int m = sh[0], n = sh[1], k = sh[2];
    for (int ta = 0; ta < 2; ++ta)
      for (int tb = 0; tb < 2; ++tb)
        for (int acc = 0; acc < 2; ++acc) {
          const int lda = (ta ? m : k) + 3, ldb = (tb ? k : n) + 1, ldc = n + 4;
          const auto A = randomVec(static_cast<std::size_t>(ta ? k : m) * lda, rng);
          const auto B = randomVec(static_cast<std::size_t>(tb ? n : k) * ldb, rng);
          const auto C0 = randomVec(static_cast<std::size_t>(m) * ldc, rng);
          std::vector<float> c16 = C0, c32 = C0;
          {
            const gemm::PrecisionScope scope(Precision::Bf16);
            gemm::matmul(m, n, k, A.data(), lda, ta, B.data(), ldb, tb, c16.data(), ldc, acc);
          }
          EXPECT_EQ(gemm::threadPrecision(), Precision::Fp32);  // the scope restored it
          gemm::matmul(m, n, k, A.data(), lda, ta, B.data(), ldb, tb, c32.data(), ldc, acc);
          const std::vector<double> ref = reference(m, n, k, A, lda, ta, B, ldb, tb, C0, ldc, acc);
          // bf16 keeps 8 significant bits: each operand's rounding error is at most 2^-9
          // relative, so a product's error is at most about 2^-8 of the sum of |a_il b_lj|;
          // random signs make the Frobenius error of the whole product ~ 2^-9 of its norm.
          double e16 = 0, e32 = 0, norm = 0;
          for (int i = 0; i < m; ++i)
            for (int j = 0; j < n; ++j) {
              const double r = ref[i * ldc + j];
              e16 += (c16[i * ldc + j] - r) * (c16[i * ldc + j] - r);
              e32 += (c32[i * ldc + j] - r) * (c32[i * ldc + j] - r);
              norm += r * r;
            }
          const std::string at = "m=" + std::to_string(m) + " n=" + std::to_string(n) + " k=" + std::to_string(k) +
                                 " ta=" + std::to_string(ta) + " tb=" + std::to_string(tb) + " acc=" +
                                 std::to_string(acc);
          const double rel16 = std::sqrt(e16 / norm), rel32 = std::sqrt(e32 / norm);
          EXPECT_LT(rel16, 8e-3) << at;   // 2^-7: twice the worst case of random rounding
          EXPECT_GT(rel16, 10 * rel32) << at;  // the product did run in bf16
          for (int i = 0; i < m; ++i)  // C's padding is untouched
            for (int j = n; j < ldc; ++j) EXPECT_EQ(c16[i * ldc + j], C0[i * ldc + j]) << at;
        }
  }
}

TEST(Bf16, LanePairTasksRunInThePostersPrecision) {
  if (!gemm::bf16Available()) GTEST_SKIP() << "bf16 not available here (see the test above)";
  LanePair lanes(2);
  for (Precision p : {Precision::Bf16, Precision::Fp32, Precision::Bf16}) {
    const gemm::PrecisionScope scope(p);
    Precision seen0 = Precision::Fp32, seen1 = Precision::Fp32;
    lanes.run([&] { seen0 = gemm::threadPrecision(); }, [&] { seen1 = gemm::threadPrecision(); });
    EXPECT_EQ(seen0, p);
    EXPECT_EQ(seen1, p);
  }
}

TEST(Bf16, SacUpdateFollowsFp32AndIgnoresTheThreadCount) {
  if (!gemm::bf16Available()) GTEST_SKIP() << "bf16 not available here (see the first test)";
  const ReplayBuffer buf = buffer(config(Precision::Fp32, 1), 1500);
  Sac f32(config(Precision::Fp32, 1)), b1(config(Precision::Bf16, 1)), b2(config(Precision::Bf16, 2));
  double closs32 = 0, closs16 = 0;
  for (int i = 0; i < 200; ++i) {
    const UpdateStats s32 = f32.update(buf), s1 = b1.update(buf), s2 = b2.update(buf);
    EXPECT_EQ(s1.critic_loss, s2.critic_loss) << "update " << i;  // bf16 is deterministic per update too
    EXPECT_EQ(s1.actor_loss, s2.actor_loss) << "update " << i;
    ASSERT_TRUE(std::isfinite(s1.critic_loss) && std::isfinite(s1.actor_loss)) << "update " << i;
    if (i >= 150) {
      closs32 += s32.critic_loss / 50;
      closs16 += s1.critic_loss / 50;
    }
  }
  EXPECT_EQ(b1.core().actorParams(), b2.core().actorParams());
  EXPECT_EQ(b1.core().criticParams(), b2.core().criticParams());
  EXPECT_NE(b1.core().criticParams(), f32.core().criticParams());  // bf16 did change the arithmetic
  // 200 updates from the same seed and batches: the weights stay close to the fp32 run's
  const auto& w32 = f32.core().criticParams();
  const auto& w16 = b1.core().criticParams();
  double d = 0, n = 0;
  for (std::size_t i = 0; i < w32.size(); ++i) {
    d += (w16[i] - w32[i]) * (w16[i] - w32[i]);
    n += w32[i] * w32[i];
  }
  EXPECT_LT(std::sqrt(d / n), 0.02);
  EXPECT_NEAR(closs16, closs32, 0.1 * closs32 + 1e-3);
  // the policy's actions are fp32 in both: same observation, deterministic actions close
  std::vector<float> obs(17, 0.2f), a32(6), a16(6);
  f32.act(obs.data(), 1, a32.data(), true);
  b1.act(obs.data(), 1, a16.data(), true);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(a16[j], a32[j], 0.05);
}

// sac.precision auto: bf16 where it can run, fp32 elsewhere; never refused, and no product runs
// at "Auto" itself.
TEST(Bf16, AutoIsBf16WhereAvailableAndFp32Elsewhere) {
  SacConfig c = config(Precision::Auto, 1);
  EXPECT_NO_THROW(c.validate());
  const Precision want = gemm::bf16Available() ? Precision::Bf16 : Precision::Fp32;
  EXPECT_EQ(c.resolvedPrecision(), want);
  EXPECT_EQ(config(Precision::Fp32, 1).resolvedPrecision(), Precision::Fp32);
  EXPECT_THROW(gemm::setThreadPrecision(Precision::Auto), std::invalid_argument);
  EXPECT_EQ(gemm::threadPrecision(), Precision::Fp32);
  // an Auto agent updates exactly like one configured with what Auto resolves to
  const ReplayBuffer buf = buffer(config(Precision::Fp32, 1), 600);
  Sac a(c), b(config(want, 1));
  EXPECT_EQ(a.config().precision, want);  // the agent's own config records the resolved value
  for (int i = 0; i < 20; ++i) {
    const UpdateStats sa = a.update(buf), sb = b.update(buf);
    EXPECT_EQ(sa.critic_loss, sb.critic_loss) << "update " << i;
  }
  EXPECT_EQ(a.core().criticParams(), b.core().criticParams());
}
