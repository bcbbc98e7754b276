#include "signal/fir_filter.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <opencv2/core.hpp>

namespace divenav {
namespace {

constexpr std::size_t kChunk = 2048;  // outputs per tile: the tile and its inputs stay in cache

// Causal convolution with the input held at x[0] before the start. Tap-outer loops over tiles of
// outputs: each y[i] still sums its taps in order k = 0..N (the same result as a plain loop),
// but the inner loop runs over independent outputs, which the compiler vectorises.
std::vector<double> convolve_held(const std::vector<double>& b, const std::vector<double>& x) {
  const std::size_t taps = b.size();
  const std::size_t n = x.size();
  std::vector<double> y(n, 0.0);
  if (n == 0) return y;
  const std::size_t head = std::min(n, taps - 1);  // outputs that see the held value
  for (std::size_t i = 0; i < head; ++i) {
    double sum = 0.0;
    for (std::size_t k = 0; k <= i; ++k) sum += b[k] * x[i - k];
    for (std::size_t k = i + 1; k < taps; ++k) sum += b[k] * x[0];
    y[i] = sum;
  }
  for (std::size_t start = head; start < n; start += kChunk) {
    const std::size_t stop = std::min(n, start + kChunk);
    const auto length = static_cast<Eigen::Index>(stop - start);
    Eigen::Map<Eigen::VectorXd> tile(y.data() + start, length);
    for (std::size_t k = 0; k < taps; ++k) {
      // start >= head = taps - 1 >= k: the inputs x[start - k ..] exist.
      tile += b[k] * Eigen::Map<const Eigen::VectorXd>(x.data() + (start - k), length);
    }
  }
  return y;
}

// x extended by `pad` samples at each end, reflected oddly about the end values.
std::vector<double> odd_reflection(const std::vector<double>& x, std::size_t pad) {
  const std::size_t n = x.size();
  std::vector<double> padded;
  padded.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) padded.push_back(2.0 * x.front() - x[k]);
  padded.insert(padded.end(), x.begin(), x.end());
  for (std::size_t k = 1; k <= pad; ++k) padded.push_back(2.0 * x.back() - x[n - 1 - k]);
  return padded;
}

// Forward then backward through b is a multiplication of the spectrum by |B(f)|^2. Done by one
// DFT pair its cost does not grow with the filter's length (a long filter is what a low band
// edge needs). Every output kept lies at least `order` samples inside `padded`, so the circular
// convolution never wraps into it and the result is the time-domain one up to rounding.
std::vector<double> zero_phase_by_dft(const std::vector<double>& b,
                                      const std::vector<double>& padded) {
  const int n = cv::getOptimalDFTSize(static_cast<int>(padded.size()));
  cv::Mat x = cv::Mat::zeros(1, n, CV_64F);
  std::copy(padded.begin(), padded.end(), x.ptr<double>());
  cv::Mat kernel = cv::Mat::zeros(1, n, CV_64F);
  std::copy(b.begin(), b.end(), kernel.ptr<double>());
  cv::dft(x, x);
  cv::dft(kernel, kernel);
  cv::mulSpectrums(x, kernel, x, 0, false);
  cv::mulSpectrums(x, kernel, x, 0, true);
  cv::dft(x, x, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  const double* values = x.ptr<double>();
  return {values, values + padded.size()};
}

// Forward through b, then backward, in the time domain (short filters or series).
std::vector<double> zero_phase_by_convolution(const std::vector<double>& b,
                                              std::vector<double> work) {
  work = convolve_held(b, work);
  std::reverse(work.begin(), work.end());
  work = convolve_held(b, work);
  std::reverse(work.begin(), work.end());
  return work;
}

}  // namespace

std::size_t zero_phase_support(const FirDesign& design, double energy_fraction) {
  const std::vector<double>& b = design.coefficients;
  std::vector<double> lag_energy(b.size());  // c[lag]^2, c the autocorrelation of b
  double total = 0.0;
  for (std::size_t lag = 0; lag < b.size(); ++lag) {
    double c = 0.0;
    for (std::size_t k = 0; k + lag < b.size(); ++k) c += b[k] * b[k + lag];
    lag_energy[lag] = c * c;
    total += lag == 0 ? c * c : 2.0 * c * c;
  }
  double inside = lag_energy.empty() ? 0.0 : lag_energy[0];
  std::size_t half = 0;
  while (half + 1 < b.size() && inside < energy_fraction * total)
    inside += 2.0 * lag_energy[++half];
  return half;
}

FilteredSignal filter_causal(const FirDesign& design, const std::vector<double>& x) {
  FilteredSignal out;
  out.values = convolve_held(design.coefficients, x);
  out.transient_start = std::min(x.size(), static_cast<std::size_t>(design.order()));
  out.delay_s = design.group_delay_s();
  return out;
}

FilteredSignal filter_zero_phase(const FirDesign& design, const std::vector<double>& x) {
  FilteredSignal out;
  if (x.empty()) return out;
  const auto order = static_cast<std::size_t>(design.order());
  const std::size_t pad = std::min(3 * order, x.size() - 1);
  // The DFT pays from a few dozen taps on; it needs the full padding (see zero_phase_by_dft).
  constexpr std::size_t kDftFromOrder = 48;
  const std::vector<double> work =
      order >= kDftFromOrder && pad >= order
          ? zero_phase_by_dft(design.coefficients, odd_reflection(x, pad))
          : zero_phase_by_convolution(design.coefficients, odd_reflection(x, pad));
  out.values.assign(work.begin() + static_cast<std::ptrdiff_t>(pad),
                    work.begin() + static_cast<std::ptrdiff_t>(pad + x.size()));
  out.transient_start = std::min(x.size(), order);
  out.transient_end = std::min(x.size() - out.transient_start, order);
  return out;
}

}  // namespace divenav
