#pragma once
// Band powers of short signals for the spectral features (SPEC section 4), with Eigen's FFT module.
//
// A segment of n samples is first detrended by the straight line through its first and last sample, so a steady
// straight move has no power and only deviations from it (arcs, bobbing, jerks) do; the DC bin is then dropped.
// The K = floor(n/2) non-DC bins k = 1..K carry the one-sided power P_k = c_k |X_k|^2 / n^2 with c_k = 2, except
// c = 1 for the Nyquist bin of an even n, so that a sinusoid of amplitude A in bin k has P_k = A^2 / 2 and the
// P_k sum to the mean square of the detrended segment. The low band is bins 1..floor(K/2), the high band the
// remaining bins floor(K/2)+1..K (n = 10: low {1, 2}, high {3, 4, 5}); each feature is the mean P_k over its
// band, 0 for an empty band.

#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace coactive {

struct BandPower {
  double low = 0.0;
  double high = 0.0;
};

/// Computes BandPower of segments. Holds scratch buffers and FFT plans: not thread-safe, use one per thread.
class SpectrumAnalyzer {
 public:
  /// naive_dft: evaluate the DFT sum directly (O(n^2), the straightforward reference) instead of the FFT.
  explicit SpectrumAnalyzer(bool naive_dft = false);

  /// Band powers of samples[0], samples[stride], ..., samples[(n-1)*stride]. n < 2 gives zeros.
  BandPower bandPower(const double* samples, int n, int stride = 1);

 private:
  bool naive_dft_;
  Eigen::FFT<double> fft_;
  std::vector<double> detrended_;
  std::vector<std::complex<double>> spectrum_;
};

}  // namespace coactive
