// use_treward: builds a reward with treward's core API, evaluates it (one state and a batch,
// which passes Eigen objects across the library boundary), converts it to the generated
// treward/RewardModel message and back, and prints what the test checks.
#include <cstdio>
#include <exception>
#include <string>

#include <Eigen/Core>
#include <treward/RewardModel.h>

#include "treward/core/reward_model.h"
#include "treward/ros/conversions.h"

int main() {
  using treward::core::Monomial;
  try {
    Eigen::VectorXd offset(2), scale(2), weights(2);
    offset << 0.0, 1.0;
    scale << 1.0, 2.0;
    weights << 2.0, -0.5;
    // R(s) = 2 z0 - 0.5 z1^2, z = (s - offset) / scale
    const treward::core::RewardModel model(
        "downstream", {"x", "v"}, treward::core::Normalizer(offset, scale),
        {Monomial::fromFactors({0}), Monomial::fromFactors({1, 1})}, weights);

    const double s[2] = {1.5, 3.0};  // z = (1.5, 1.0): R = 3 - 0.5 = 2.5
    treward::RowMatrixXd batch(2, 2);
    batch << 1.5, 3.0, -1.0, 1.0;  // second: z = (-1, 0): R = -2
    const Eigen::VectorXd rb = model.evaluateBatch(batch);

    const treward::RewardModel msg = treward::rosio::toMsg(model);
    const treward::core::RewardModel back = treward::rosio::fromMsg(msg);

    std::printf("reward %.6f\n", model.evaluate(s));
    std::printf("batch %.6f %.6f\n", rb[0], rb[1]);
    std::printf("expression %s\n", model.expression().c_str());
    std::printf("message terms %zu task %s\n", msg.terms.size(), msg.task.c_str());
    std::printf("roundtrip %.6f\n", back.evaluate(s));
#ifdef __AVX2__
    std::printf("avx2 1\n");
#else
    std::printf("avx2 0\n");
#endif
    std::printf("eigen_max_align_bytes %d\n", static_cast<int>(EIGEN_MAX_ALIGN_BYTES));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "use_treward: %s\n", e.what());
    return 1;
  }
  return 0;
}
