#include "scan/no_echo.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace manifold::scan {

namespace {

// Whether the bin at `bin` stands out of the non-empty bins around it (its direct neighbours
// excluded: a placeholder printed with jitter fills two adjacent bins).
bool IsSpike(const std::map<long, std::size_t>& counts, long bin, std::size_t count,
             long context_bins, double ratio) {
  std::size_t sum = 0, bins = 0;
  for (auto it = counts.lower_bound(bin - context_bins);
       it != counts.end() && it->first <= bin + context_bins; ++it) {
    if (std::abs(it->first - bin) <= 1) continue;
    sum += it->second;
    ++bins;
  }
  const double mean = bins > 0 ? static_cast<double>(sum) / static_cast<double>(bins) : 0.0;
  return static_cast<double>(count) >= ratio * std::max(mean, 1.0);
}

}  // namespace

NoEchoPlaceholders FindNoEchoPlaceholders(const std::vector<const LaserScan*>& scans,
                                          const NoEchoOptions& o) {
  std::vector<float> all;
  for (const LaserScan* s : scans) {
    for (const float r : s->ranges_m) {
      if (std::isfinite(r) && r > 0.0f) all.push_back(r);
    }
  }
  NoEchoPlaceholders out;
  if (all.empty()) return out;
  const std::size_t k = std::min(all.size() - 1, static_cast<std::size_t>(o.min_quantile *
                                                                          all.size()));
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k), all.end());
  const double top = all[k];
  std::map<long, std::size_t> counts;  // bins from top - context up
  for (const float r : all) {
    if (r >= top - o.context_m) ++counts[std::lround(r / o.bin_m)];
  }
  const std::size_t min_count = std::max(
      o.min_count, static_cast<std::size_t>(std::ceil(o.min_share * static_cast<double>(all.size()))));
  const long context_bins = std::lround(o.context_m / o.bin_m);
  for (const auto& [bin, count] : counts) {
    const double value = static_cast<double>(bin) * o.bin_m;
    if (count < min_count || value < top - 0.5 * o.bin_m) continue;
    if (IsSpike(counts, bin, count, context_bins, o.spike_ratio)) out.values_m.push_back(value);
  }
  if (out.values_m.empty()) return out;
  out.threshold_m = out.values_m.front() - 0.5 * o.bin_m;
  for (const float r : all) out.readings += r >= *out.threshold_m ? 1 : 0;
  return out;
}

void MarkNoEcho(LaserScan& scan, double threshold_m) {
  scan.range_max_m = scan.range_max_m > 0.0 ? std::min(scan.range_max_m, threshold_m) : threshold_m;
}

}  // namespace manifold::scan
