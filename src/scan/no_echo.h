// No-echo placeholders of a laser log. Many lasers and loggers write a fixed value where a beam
// got no return: 81.91 m (SICK, Freiburg logs), 81.83, 50.0, 51.15, 32.76 m and others are seen
// in public CARMEN logs; some have a dummy beam that reads the same value in every scan. Drawn
// as real echoes they paint fans of false free space and anchor matches to walls that are not
// there. A placeholder shows as a spike in the histogram of the readings: one value (to the
// centimetre) repeated across many beams, far more often than the values around it, at the top
// of the log's ranges. Every reading at or above the lowest such spike counts as no echo.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "scan/laser_scan.h"

namespace manifold::scan {

struct NoEchoOptions {
  double bin_m = 0.01;         // readings are compared to the centimetre
  double context_m = 1.0;      // a spike stands out of the readings within this of it...
  double spike_ratio = 10.0;   // ...by this factor over their mean count per bin
  std::size_t min_count = 30;  // and is repeated at least this often...
  double min_share = 2e-4;     // ...and on at least this share of all readings
  // A placeholder is beyond the log's real returns: at or above this quantile of the readings.
  double min_quantile = 0.9;
};

struct NoEchoPlaceholders {
  std::optional<double> threshold_m;  // readings >= this are no echo; none found: nullopt
  std::vector<double> values_m;       // the spikes found, ascending
  std::size_t readings = 0;           // readings at or above the threshold
};

// Looks for placeholders over all readings of `scans` (finite, positive ones).
NoEchoPlaceholders FindNoEchoPlaceholders(const std::vector<const LaserScan*>& scans,
                                          const NoEchoOptions& options = {});

// Makes readings at or above threshold_m no echo (LaserScan::range_max_m is lowered to it);
// the ranges themselves stay as measured.
void MarkNoEcho(LaserScan& scan, double threshold_m);

}  // namespace manifold::scan
