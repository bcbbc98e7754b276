#pragma once
// Applying a designed FIR filter to a uniformly sampled series, causally (as the seed did, with
// R's `filter`) or with zero phase (forward-backward, like `filtfilt`). Samples whose value
// depends on the edge padding rather than on data are flagged, so plots and detectors skip them:
// the seed's "counter-intuitive artefacts" in the first 10–15 s were exactly such samples (two
// 100-tap filters in cascade at 15 Hz settle after 200 samples = 13.3 s).
#include <cstddef>
#include <vector>

#include "signal/fir_design.hpp"

namespace divenav {

struct FilteredSignal {
  std::vector<double> values;
  // The first `transient_start` and last `transient_end` values depend on padding, not data.
  std::size_t transient_start = 0;
  std::size_t transient_end = 0;
  double delay_s = 0.0;  // how late a feature appears in `values` (causal: order/2; else 0)

  [[nodiscard]] std::size_t size() const { return values.size(); }
  [[nodiscard]] bool is_transient(std::size_t i) const {
    return i < transient_start || i + transient_end >= values.size();
  }
};

// y[n] = sum_k b[k] x[n-k]. Before the first sample the input is held at x[0] (the steady state
// of a signal that was constant before the log began, instead of fir1's zeros, which would turn
// gravity into a 9.81 m/s² step). The first `order` outputs are flagged; delay_s = order / 2 /
// rate.
[[nodiscard]] FilteredSignal filter_causal(const FirDesign& design, const std::vector<double>& x);

// Zero phase: the series is extended at both ends by odd reflection about its end values
// (2 x[0] - x[k], MATLAB filtfilt's padding, 3 * order samples), filtered forward, then backward.
// The magnitude response is |H(f)|² and the phase is zero. The first and last `order` outputs
// depend on the reflection and are flagged.
[[nodiscard]] FilteredSignal filter_zero_phase(const FirDesign& design,
                                               const std::vector<double>& x);

// Half-width in samples of the zero-phase kernel (b convolved with its reverse, lags -order..order)
// that holds `energy_fraction` of its energy: beyond it, what the padding contributes to a value is
// negligible even though the kernel formally reaches `order` samples.
[[nodiscard]] std::size_t zero_phase_support(const FirDesign& design, double energy_fraction);

}  // namespace divenav
