#include "signal/fir_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "signal/fir_design.hpp"

namespace divenav {
namespace {

constexpr double kPi = std::numbers::pi;

// fir1 takes cut-offs normalised to Nyquist; at rate 2 Hz the Nyquist frequency is 1 Hz, so the
// spec's hertz equal fir1's Wn.
FirDesign fir1(int order, double w_low, FirBand band = FirBand::lowpass, double w_high = 0.9) {
  return design_fir1({band, order, w_low, w_high, 2.0});
}

// Reference coefficients derived by hand from fir1's definition (hamming(L) times the truncated
// ideal response, then scaled), e.g. fir1(2, 0.5): ideal [1/pi, 0.5, 1/pi], hamming(3) =
// [0.08, 1, 0.08], windowed [0.025465, 0.5, 0.025465], divided by the sum 0.550930.
TEST(FirDesign, MatchesFir1LowPassByHand) {
  const FirDesign b = fir1(2, 0.5);
  ASSERT_EQ(b.coefficients.size(), 3u);
  EXPECT_NEAR(b.coefficients[0], 0.046222, 1e-6);
  EXPECT_NEAR(b.coefficients[1], 0.907557, 1e-6);
  EXPECT_NEAR(b.coefficients[2], 0.046222, 1e-6);
}

// fir1(3, 0.5): offsets m = ±1.5, ±0.5; ideal 0.5 sinc(0.5 m) = 0.150053, 0.450158;
// hamming(4) = [0.08, 0.77, 0.77, 0.08]; windowed sum 0.717252.
TEST(FirDesign, MatchesFir1OddOrderByHand) {
  const FirDesign b = fir1(3, 0.5);
  ASSERT_EQ(b.coefficients.size(), 4u);
  EXPECT_NEAR(b.coefficients[0], 0.016736, 1e-6);
  EXPECT_NEAR(b.coefficients[1], 0.483264, 1e-6);
  EXPECT_NEAR(b.coefficients[3], 0.016736, 1e-6);
}

// fir1(4, 0.5, 'high'): ideal delta - 0.5 sinc(0.5 m) = [0, -1/pi, 0.5, -1/pi, 0];
// hamming(5) = [0.08, 0.54, 1, 0.54, 0.08]; gain at Nyquist 0.843775.
TEST(FirDesign, MatchesFir1HighPassByHand) {
  const FirDesign b = fir1(4, 0.5, FirBand::highpass);
  ASSERT_EQ(b.coefficients.size(), 5u);
  EXPECT_NEAR(b.coefficients[0], 0.0, 1e-12);
  EXPECT_NEAR(b.coefficients[1], -0.203712, 1e-6);
  EXPECT_NEAR(b.coefficients[2], 0.592575, 1e-6);
  EXPECT_FALSE(b.order_raised);
}

// fir1(2, [0.2 0.6]): ideal [0.115635, 0.4, 0.115635]; windowed by [0.08, 1, 0.08]; scaled to
// unit gain at the band centre 0.4 (0.2 cycles/sample): 0.4 + 2 * 0.0092508 cos(0.4 pi).
TEST(FirDesign, MatchesFir1BandPassByHand) {
  const FirDesign b = fir1(2, 0.2, FirBand::bandpass, 0.6);
  ASSERT_EQ(b.coefficients.size(), 3u);
  EXPECT_NEAR(b.coefficients[0], 0.022801, 1e-6);
  EXPECT_NEAR(b.coefficients[1], 0.985909, 1e-6);
}

TEST(FirDesign, RaisesOddHighPassOrderLikeFir1) {
  const FirDesign b = fir1(5, 0.3, FirBand::highpass);
  EXPECT_TRUE(b.order_raised);
  EXPECT_EQ(b.order(), 6);
  EXPECT_EQ(b.coefficients.size(), 7u);
  EXPECT_NEAR(gain_at(b, 1.0), 1.0, 1e-12);
}

TEST(FirDesign, RejectsBadSpecs) {
  EXPECT_THROW((void)design_fir1({FirBand::lowpass, 0, 1.0, 0.0, 15.0}), std::invalid_argument);
  EXPECT_THROW((void)design_fir1({FirBand::lowpass, 10, 8.0, 0.0, 15.0}), std::invalid_argument);
  EXPECT_THROW((void)design_fir1({FirBand::bandpass, 10, 4.0, 0.5, 15.0}), std::invalid_argument);
  EXPECT_THROW((void)design_fir1({FirBand::lowpass, 10, 1.0, 0.0, 0.0}), std::invalid_argument);
}

// The seed's band-pass: 100th order, 0.5–4 Hz, at 15 Hz.
TEST(FirDesign, SeedBandPassResponse) {
  const FirDesign b = design_fir1({FirBand::bandpass, 100, 0.5, 4.0, 15.0});
  EXPECT_NEAR(gain_at(b, 2.25), 1.0, 1e-12);  // fir1's scaling point
  for (double f = 1.0; f <= 3.5; f += 0.1) EXPECT_NEAR(gain_at(b, f), 1.0, 0.01) << f << " Hz";
  // A windowed sinc passes half the amplitude (-6 dB) at its cut-offs.
  EXPECT_NEAR(gain_at(b, 0.5), 0.5, 0.02);
  EXPECT_NEAR(gain_at(b, 4.0), 0.5, 0.02);
  // Hamming: the stop band is ~53 dB down beyond one transition width (3.3 rate / order = 0.5 Hz).
  EXPECT_LT(gain_at(b, 0.0), 1e-2);  // gravity (DC) removed
  for (double f = 4.6; f <= 7.5; f += 0.1) EXPECT_LT(gain_at(b, f), 3e-3) << f << " Hz";
}

TEST(FirDesign, SeedLowPassResponse) {
  const FirDesign b = design_fir1({FirBand::lowpass, 100, 0.5, 0.0, 15.0});
  EXPECT_NEAR(gain_at(b, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(gain_at(b, 0.1), 1.0, 0.01);
  EXPECT_NEAR(gain_at(b, 0.5), 0.5, 0.02);
  for (double f = 1.1; f <= 7.5; f += 0.1) EXPECT_LT(gain_at(b, f), 3e-3) << f << " Hz";
  EXPECT_DOUBLE_EQ(b.group_delay_s(), 50.0 / 15.0);
  EXPECT_DOUBLE_EQ(b.settle_time_s(), 100.0 / 15.0);
}

TEST(FirDesign, HighPassResponse) {
  const FirDesign b = design_fir1({FirBand::highpass, 200, 5.0, 0.0, 100.0});
  EXPECT_NEAR(gain_at(b, 50.0), 1.0, 1e-12);
  EXPECT_NEAR(gain_at(b, 20.0), 1.0, 0.01);
  EXPECT_NEAR(gain_at(b, 5.0), 0.5, 0.02);
  EXPECT_LT(gain_at(b, 0.0), 3e-3);
  EXPECT_LT(gain_at(b, 2.0), 3e-3);
}

// Linear phase: the phase of H(f) is -2 pi f (order / 2) / rate at every pass-band frequency.
TEST(FirDesign, PhaseIsLinearWithHalfOrderDelay) {
  const FirDesign b = design_fir1({FirBand::bandpass, 100, 0.5, 4.0, 15.0});
  for (double f : {1.0, 2.0, 3.0}) {
    const std::complex<double> h = frequency_response(b, f);
    const std::complex<double> undelayed = h * std::polar(1.0, 2.0 * kPi * f * 50.0 / 15.0);
    EXPECT_NEAR(undelayed.imag(), 0.0, 1e-9) << f;
    EXPECT_GT(undelayed.real(), 0.0) << f;
  }
}

std::vector<double> sine(std::size_t n, double f_hz, double rate_hz, double offset = 0.0) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = offset + std::sin(2.0 * kPi * f_hz * i / rate_hz);
  return x;
}

TEST(FirFilter, CausalOutputIsDelayedByHalfTheOrder) {
  const FirDesign b = design_fir1({FirBand::bandpass, 100, 0.5, 4.0, 15.0});
  const std::vector<double> x = sine(1500, 2.0, 15.0, 9.81);  // gravity plus a 2 Hz kick
  const FilteredSignal y = filter_causal(b, x);
  EXPECT_EQ(y.transient_start, 100u);
  EXPECT_EQ(y.transient_end, 0u);
  EXPECT_DOUBLE_EQ(y.delay_s, 50.0 / 15.0);
  const double g = gain_at(b, 2.0);
  const double dc_leak = frequency_response(b, 0.0).real() * 9.81;  // below 1e-2 of gravity
  for (std::size_t i = 100; i < x.size(); ++i) {
    EXPECT_NEAR(y.values[i], g * (x[i - 50] - 9.81) + dc_leak, 1e-9) << i;
  }
  EXPECT_TRUE(y.is_transient(99));
  EXPECT_FALSE(y.is_transient(100));
}

TEST(FirFilter, CausalLowPassHoldsAConstantFromTheFirstSample) {
  const FirDesign b = design_fir1({FirBand::lowpass, 100, 0.5, 0.0, 15.0});
  const FilteredSignal y = filter_causal(b, std::vector<double>(300, 9.81));
  for (double v : y.values) EXPECT_NEAR(v, 9.81, 1e-12);
}

TEST(FirFilter, ZeroPhaseHasNoDelayAndSquaredGain) {
  const FirDesign b = design_fir1({FirBand::bandpass, 100, 0.5, 4.0, 15.0});
  const std::vector<double> x = sine(1500, 0.7, 15.0, 9.81);
  const FilteredSignal y = filter_zero_phase(b, x);
  EXPECT_EQ(y.transient_start, 100u);
  EXPECT_EQ(y.transient_end, 100u);
  EXPECT_DOUBLE_EQ(y.delay_s, 0.0);
  const double g2 = std::pow(gain_at(b, 0.7), 2);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (y.is_transient(i)) continue;
    EXPECT_NEAR(y.values[i], g2 * (x[i] - 9.81), 1e-6) << i;
  }
}

// Odd reflection continues a straight line exactly, so a low-pass returns a ramp unchanged even
// in the flagged edge samples (zero padding or even reflection would bend it).
TEST(FirFilter, ZeroPhaseEdgesFollowATrend) {
  const FirDesign b = design_fir1({FirBand::lowpass, 60, 0.5, 0.0, 15.0});
  std::vector<double> x(400);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 3.0 + 0.01 * static_cast<double>(i);
  const FilteredSignal y = filter_zero_phase(b, x);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(y.values[i], x[i], 1e-9) << i;
}

// A long filter is applied through the DFT: the result is the zero-phase kernel (b convolved with
// its reverse) summed directly over the series, away from the padded edges.
TEST(FirFilter, LongZeroPhaseFilterMatchesTheDirectSum) {
  const FirDesign b = design_fir1({FirBand::bandpass, 400, 0.22, 4.0, 20.0});
  std::vector<double> x(3000);
  std::uint64_t state = 12345;
  for (double& v : x) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    v = 9.81 + static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
  }
  const FilteredSignal y = filter_zero_phase(b, x);
  const std::vector<double>& c = b.coefficients;
  const auto n = static_cast<long>(c.size());
  for (long i = 400; i < 2600; i += 37) {
    double direct = 0.0;
    for (long j = 0; j < n; ++j) {
      for (long k = 0; k < n; ++k) direct += c[j] * c[k] * x[i + k - j];
    }
    EXPECT_NEAR(y.values[i], direct, 1e-9) << i;
  }
}

// The zero-phase kernel of the 36 s kick band has nearly all its energy within a few seconds: the
// frames beyond that from an edge do not depend on the padding.
TEST(FirFilter, ZeroPhaseSupportHoldsTheKernelsEnergy) {
  const FirDesign seed = design_fir1({FirBand::bandpass, 100, 0.5, 4.0, 15.0});
  const FirDesign kick_band = design_fir1({FirBand::bandpass, 720, 0.27, 4.0, 20.0});
  EXPECT_LE(zero_phase_support(seed, 1.0), 100u);         // at most the order
  EXPECT_LT(zero_phase_support(seed, 0.999), 40u);        // under 2.7 s at 15 Hz
  EXPECT_LT(zero_phase_support(kick_band, 0.999), 140u);  // under 7 s at 20 Hz
  EXPECT_GT(zero_phase_support(kick_band, 0.999), 40u);
}

TEST(FirFilter, ShortSeriesAreAllTransient) {
  const FirDesign b = design_fir1({FirBand::lowpass, 100, 0.5, 0.0, 15.0});
  const FilteredSignal y = filter_zero_phase(b, {1.0, 2.0, 3.0});
  ASSERT_EQ(y.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(y.is_transient(i));
  EXPECT_TRUE(filter_zero_phase(b, {}).values.empty());
}

}  // namespace
}  // namespace divenav
