// The DCT side of the model (dct.h, docs/models.md §3): the basis against LTD's get_dct_matrix
// (numpy, tests/reference/protocol_reference.py), its orthonormality, exact round trips and the
// projection property on real trajectories, and LTD's padding indices.
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "model/dataset.h"
#include "model/dct.h"
#include "model_test_util.h"
#include "motion/joint_set.h"

namespace mocast::model {
namespace {

using testing::runReferenceJson;
using testing::sharedData;

// Node trajectories of `frames` frames of a real CMU test clip: [frames × 75], row-major.
std::vector<double> realTrajectories(int first, int frames) {
  auto seq = loadDatasetSequence(sharedData() + "/cmu/test/basketball/basketball_1.txt");
  EXPECT_TRUE(seq.ok()) << seq.error().format();
  const motion::JointSet& set = motion::cmu25();
  std::vector<double> out;
  for (int f = first; f < first + frames; ++f)
    for (int j : set.used)
      for (int a = 0; a < 3; ++a) out.push_back(seq->at(f, j)[a]);
  return out;
}

TEST(Dct, BasisEqualsLtdGetDctMatrixAndItsInverseIsTheTranspose) {
  for (int n : {20, 35}) {
    nlohmann::json ref = runReferenceJson("protocol_reference.py", "dct " + std::to_string(n));
    ASSERT_FALSE(ref.is_null());
    std::vector<double> d = dctMatrix(n);
    double maxDct = 0, maxIdct = 0;
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i) {
        maxDct = std::max(maxDct, std::abs(d[size_t(k) * n + i] - ref["dct"][k][i].get<double>()));
        // LTD decodes with inv(D); mocast with D^T.
        maxIdct =
            std::max(maxIdct, std::abs(d[size_t(k) * n + i] - ref["idct"][i][k].get<double>()));
      }
    EXPECT_LT(maxDct, 1e-14) << "n = " << n;
    EXPECT_LT(maxIdct, 1e-12) << "n = " << n;
  }
}

TEST(Dct, HandComputedEntries) {
  // N = 4: w_0 = sqrt(1/4) = 0.5, w_k = sqrt(2/4); D[2][0] = sqrt(1/2) cos(pi/4) = 0.5,
  // D[1][3] = sqrt(1/2) cos(7 pi/8) = -0.653281482438188...
  std::vector<double> d = dctMatrix(4);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(d[i], 0.5);
  EXPECT_NEAR(d[2 * 4 + 0], 0.5, 1e-15);
  EXPECT_NEAR(d[1 * 4 + 3], -0.6532814824381883, 1e-15);
}

TEST(Dct, BasisIsOrthonormal) {
  for (int n : {2, 20, 35}) {
    std::vector<double> d = dctMatrix(n);
    double worst = 0;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        double dot = 0;
        for (int i = 0; i < n; ++i) dot += d[size_t(a) * n + i] * d[size_t(b) * n + i];
        worst = std::max(worst, std::abs(dot - (a == b ? 1.0 : 0.0)));
      }
    EXPECT_LT(worst, 1e-13) << "n = " << n;
  }
}

TEST(Dct, FullRoundTripOfRealTrajectoriesIsExactAndKeepsEnergy) {
  const int n = 35, width = 75;
  std::vector<double> series = realTrajectories(100, n);
  std::vector<double> coeffs = dctForward(series, n, width, n);
  std::vector<double> back = dctInverse(coeffs, n, width, n);
  double worst = 0, energySeries = 0, energyCoeffs = 0;
  for (size_t i = 0; i < series.size(); ++i) {
    worst = std::max(worst, std::abs(back[i] - series[i]));
    energySeries += series[i] * series[i];
    energyCoeffs += coeffs[i] * coeffs[i];
  }
  EXPECT_LT(worst, 1e-9);  // positions are hundreds of mm: 1e-9 mm is round-off
  EXPECT_NEAR(energyCoeffs / energySeries, 1.0, 1e-12);  // Parseval for an orthonormal basis
  // Coefficient 0 is sqrt(N) times the mean of each trajectory.
  for (int c = 0; c < width; c += 7) {
    double mean = 0;
    for (int i = 0; i < n; ++i) mean += series[size_t(i) * width + c] / n;
    EXPECT_NEAR(coeffs[c], std::sqrt(double(n)) * mean, 1e-9);
  }
}

TEST(Dct, TruncatedRoundTripIsAProjection) {
  // LTD keeps dct_n < N coefficients: decoding and re-encoding must give the same dct_n values,
  // and the residual must be orthogonal to the kept basis (smooth real motion loses little).
  const int n = 35, keep = 30, width = 75;
  std::vector<double> series = realTrajectories(40, n);
  std::vector<double> coeffs = dctForward(series, n, width, keep);
  std::vector<double> back = dctInverse(coeffs, n, width, keep);
  std::vector<double> again = dctForward(back, n, width, keep);
  double worst = 0, residual = 0, energy = 0;
  for (size_t i = 0; i < coeffs.size(); ++i)
    worst = std::max(worst, std::abs(again[i] - coeffs[i]));
  for (size_t i = 0; i < series.size(); ++i) {
    residual += (back[i] - series[i]) * (back[i] - series[i]);
    energy += series[i] * series[i];
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(residual, 0.0);
  EXPECT_LT(residual / energy, 1e-3);  // measured 4.5e-5 on this window
}

TEST(Dct, PaddingRepeatsTheLastObservedFrame) {
  // docs/models.md §3: [0, 1, ..., input_n - 1] then input_n - 1 repeated output_n times.
  std::vector<int> expected(10);
  std::iota(expected.begin(), expected.end(), 0);
  expected.insert(expected.end(), 10, 9);
  EXPECT_EQ(paddedFrameIndices(10, 10), expected);
  std::vector<int> longTerm = paddedFrameIndices(10, 25);
  ASSERT_EQ(longTerm.size(), 35u);
  for (int i = 0; i < 35; ++i) EXPECT_EQ(longTerm[i], std::min(i, 9)) << i;
  EXPECT_EQ(paddedFrameIndices(1, 2), (std::vector<int>{0, 0, 0}));
}

}  // namespace
}  // namespace mocast::model
