// The score test against its closed form, and the projection of fitted parameters.

#include "diagnosis/score_test.h"

#include <gtest/gtest.h>

namespace beltsim::diagnosis {
namespace {

TEST(ScoreTest, OfAnExactSignatureIsItsChiSquare)
{
  // r = 2 z: the step is 2 and LM = 4 z'z, the chi^2 that step removes.
  const ProjectedFrame frame({1.0, 2.0, 4.0}, {}, Eigen::MatrixXd(3, 0));
  const Eigen::VectorXd z = frame.reduce({1.0, 2.0, -4.0});
  const Eigen::VectorXd r = frame.reduce({2.0, 4.0, -8.0});
  const Score s = score_test(r, z);
  EXPECT_NEAR(s.step, 2.0, 1e-12);
  EXPECT_NEAR(s.lm, 4.0 * 3.0, 1e-12); // z whitened is (1, 1, -1)
  EXPECT_NEAR(s.information, 3.0, 1e-12);
}

TEST(ScoreTest, SeesNothingOfWhatAFittedParameterExplains)
{
  // The residual lies along the nuisance column: after projection no candidate scores.
  Eigen::MatrixXd x(4, 1);
  x << 1.0, -1.0, 2.0, 0.5;
  const ProjectedFrame frame({1.0, 1.0, 1.0, 1.0}, {}, x);
  const Eigen::VectorXd r = frame.reduce({3.0, -3.0, 6.0, 1.5});
  EXPECT_NEAR(r.norm(), 0.0, 1e-12);
  EXPECT_EQ(frame.degrees_of_freedom(), 3u);
  // A candidate partly along the nuisance keeps only its orthogonal part: (1,1,0,0) minus its
  // projection on x, whose coefficient is x'z / x'x = 0.
  const Eigen::VectorXd z = frame.reduce({1.0, 1.0, 0.0, 0.0});
  EXPECT_NEAR(z.norm(), std::sqrt(2.0), 1e-12);
}

TEST(ProjectedFrame, WhitensASharedErrorToTheIdentity)
{
  // Covariance diag(1, 4, 9) + 2 * 1 1' on cells 0-2 and 5 on cell 3 alone: W Sigma W' = I.
  const std::vector<double> sigma = {1.0, 2.0, 3.0, 1.5};
  const ProjectedFrame frame(sigma, {{{0, 1, 2}, 2.0, {}}}, Eigen::MatrixXd(4, 0));
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(4, 4);
  for (int i = 0; i < 4; ++i)
    cov(i, i) = sigma[i] * sigma[i];
  cov.topLeftCorner(3, 3).array() += 2.0;
  Eigen::MatrixXd w(4, 4);
  for (int j = 0; j < 4; ++j) {
    std::vector<double> e(4, 0.0);
    e[j] = 1.0;
    w.col(j) = frame.whiten(e);
  }
  const Eigen::MatrixXd identity = w * cov * w.transpose();
  EXPECT_LT((identity - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ProjectedFrame, WhitensOverlappingLoadedErrorsToTheIdentity)
{
  // A pad's level (loading 1) and swing (loading a) on the same cells 0-3, and a level on cells
  // 3-4: W Sigma W' = I and the weights W'v agree with the transpose of W.
  const std::vector<double> sigma = {1.0, 2.0, 3.0, 1.5, 0.5};
  const std::vector<double> a = {2.0, -1.0, -3.0, 2.0};
  const ProjectedFrame frame(sigma,
                             {{{0, 1, 2, 3}, 2.0, {}}, {{0, 1, 2, 3}, 0.7, a}, {{3, 4}, 1.3, {}}},
                             Eigen::MatrixXd(5, 0));
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(5, 5);
  for (int i = 0; i < 5; ++i)
    cov(i, i) = sigma[i] * sigma[i];
  Eigen::VectorXd la = Eigen::VectorXd::Zero(5), one = Eigen::VectorXd::Zero(5),
                  tail = Eigen::VectorXd::Zero(5);
  for (int i = 0; i < 4; ++i) {
    la(i) = a[i];
    one(i) = 1.0;
  }
  tail(3) = tail(4) = 1.0;
  cov += 2.0 * one * one.transpose() + 0.7 * la * la.transpose() + 1.3 * tail * tail.transpose();
  Eigen::MatrixXd w(5, 5);
  for (int j = 0; j < 5; ++j) {
    std::vector<double> e(5, 0.0);
    e[j] = 1.0;
    w.col(j) = frame.whiten(e);
  }
  EXPECT_LT((w * cov * w.transpose() - Eigen::MatrixXd::Identity(5, 5)).cwiseAbs().maxCoeff(),
            1e-12);
  Eigen::VectorXd v(5);
  v << 0.3, -1.0, 2.0, 0.5, 1.5;
  EXPECT_LT((frame.weights(v) - w.transpose() * v).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SignatureCosine, IsOneForParallelAndZeroForOrthogonal)
{
  Eigen::VectorXd a(3), b(3), c(3);
  a << 1, 2, 3;
  b << -2, -4, -6;
  c << 3, 0, -1;
  EXPECT_NEAR(signature_cosine(a, b), -1.0, 1e-12);
  EXPECT_NEAR(signature_cosine(a, c), 0.0, 1e-12);
}

} // namespace
} // namespace beltsim::diagnosis
