// DCT-II basis and transforms (see dct.h).
#include "model/dct.h"

#include <cmath>

namespace mocast::model {

std::vector<double> dctMatrix(int n) {
  std::vector<double> d(size_t(n) * n);
  for (int k = 0; k < n; ++k) {
    double w = k == 0 ? std::sqrt(1.0 / n) : std::sqrt(2.0 / n);
    for (int i = 0; i < n; ++i) d[size_t(k) * n + i] = w * std::cos(M_PI * (i + 0.5) * k / n);
  }
  return d;
}

std::vector<double> dctForward(const std::vector<double>& series, int n, int width, int keep) {
  std::vector<double> d = dctMatrix(n);
  std::vector<double> out(size_t(keep) * width, 0.0);
  for (int k = 0; k < keep; ++k)
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < width; ++c)
        out[size_t(k) * width + c] += d[size_t(k) * n + i] * series[size_t(i) * width + c];
  return out;
}

std::vector<double> dctInverse(const std::vector<double>& coeffs, int n, int width, int keep) {
  std::vector<double> d = dctMatrix(n);
  std::vector<double> out(size_t(n) * width, 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < keep; ++k)
      for (int c = 0; c < width; ++c)
        out[size_t(i) * width + c] += d[size_t(k) * n + i] * coeffs[size_t(k) * width + c];
  return out;
}

std::vector<int> paddedFrameIndices(int inputN, int outputN) {
  std::vector<int> idx;
  for (int i = 0; i < inputN; ++i) idx.push_back(i);
  for (int i = 0; i < outputN; ++i) idx.push_back(inputN - 1);
  return idx;
}

}  // namespace mocast::model
