#include "coactive_learner/spectrum.h"

#include <cmath>

namespace coactive {

SpectrumAnalyzer::SpectrumAnalyzer(bool naive_dft) : naive_dft_(naive_dft) {
  fft_.SetFlag(Eigen::FFT<double>::HalfSpectrum);
}

BandPower SpectrumAnalyzer::bandPower(const double* samples, int n, int stride) {
  BandPower power;
  if (n < 2) return power;
  detrended_.resize(n);
  const double first = samples[0];
  const double slope = (samples[(n - 1) * stride] - first) / (n - 1);
  for (int i = 0; i < n; ++i) detrended_[i] = samples[i * stride] - first - slope * i;

  const int bins = n / 2;
  spectrum_.resize(bins + 1);
  if (naive_dft_) {
    for (int k = 0; k <= bins; ++k) {
      std::complex<double> sum(0.0, 0.0);
      for (int i = 0; i < n; ++i) {
        const double phase = -2.0 * M_PI * k * i / n;
        sum += detrended_[i] * std::complex<double>(std::cos(phase), std::sin(phase));
      }
      spectrum_[k] = sum;
    }
  } else {
    fft_.fwd(spectrum_.data(), detrended_.data(), n);
  }

  const int low_bins = bins / 2;
  const double scale = 1.0 / (static_cast<double>(n) * n);
  for (int k = 1; k <= bins; ++k) {
    const double weight = (n % 2 == 0 && k == bins) ? 1.0 : 2.0;
    const double p = weight * scale * std::norm(spectrum_[k]);
    (k <= low_bins ? power.low : power.high) += p;
  }
  if (low_bins > 0) power.low /= low_bins;
  if (bins - low_bins > 0) power.high /= (bins - low_bins);
  return power;
}

}  // namespace coactive
