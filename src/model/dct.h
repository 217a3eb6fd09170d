// The orthonormal DCT-II over a whole window, as LearnTrajDep builds it (docs/models.md §3):
// D[k][i] = w_k cos(pi (i + 1/2) k / N), w_0 = sqrt(1/N), w_k = sqrt(2/N). Its inverse is its
// transpose. Plain C++ (double), so the DCT can be tested without LibTorch.
#pragma once

#include <vector>

namespace mocast::model {

// N × N, row-major: row k is the k-th basis function.
std::vector<double> dctMatrix(int n);

// Coefficients (first `keep` rows of D) of each column of `series` [n × width] → [keep × width].
std::vector<double> dctForward(const std::vector<double>& series, int n, int width, int keep);
// Inverse from the first `keep` coefficients [keep × width] → [n × width].
std::vector<double> dctInverse(const std::vector<double>& coeffs, int n, int width, int keep);

// LTD's input padding: observed frames 0..inputN-1, then the last observed frame repeated
// outputN times. Returns the frame index list of length inputN + outputN.
std::vector<int> paddedFrameIndices(int inputN, int outputN);

}  // namespace mocast::model
