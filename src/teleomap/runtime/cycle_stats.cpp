#include "teleomap/runtime/cycle_stats.hpp"

#include <algorithm>
#include <cmath>

namespace teleomap::runtime {

void LatencyHistogram::record(double seconds) {
  if (!(seconds >= 0.0)) seconds = 0.0;
  const double us = seconds * 1e6;
  const auto bin = static_cast<std::size_t>(std::min(us, static_cast<double>(kBins - 1)));
  ++bins_[bin];
  ++count_;
  max_ = std::max(max_, seconds);
}

double LatencyHistogram::percentile(double p) const {
  if (count_ == 0) return 0.0;
  const auto target = static_cast<std::uint64_t>(std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(target, 1)) {
      return std::min(static_cast<double>(i + 1) * 1e-6, max_);
    }
  }
  return max_;
}

void LatencyHistogram::reset() {
  bins_.fill(0);
  count_ = 0;
  max_ = 0.0;
}

}  // namespace teleomap::runtime
