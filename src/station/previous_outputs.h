// The outputs a previous mission or replay left in an output folder, cleared before a new run
// replaces them (`manifold mission --force`, `manifold replay`; issue 13): without it a previous
// run's trajectories/<robot>.tum of robots the new run does not have stayed beside the new ones,
// and scoring read them as the new run's. Only the files manifold writes are touched, never
// anything else in the folder (ARCHITECTURE.md, "Files").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/result.h"

namespace manifold::station {

// The folder's own files: map.pgm, map.yaml, map.png, graph.g2o, landmarks.csv, summary.yaml,
// trajectory.tum. Not session.log: a mission's writer replaces it itself, and a replay may be
// reading it.
std::vector<std::string> OutputFiles();

// Removes from dir: OutputFiles(); every regular *.tum file in dir/trajectories/; the report
// bundle's files (ReportBundleFiles) in dir/report/; then those two folders if that left them
// empty. Nothing else: another file, a folder, or a .tum elsewhere stays. A missing dir clears
// nothing. Returns the number of files removed; an Error naming the first it could not remove.
Result<std::size_t> ClearPreviousOutputs(const std::string& dir);

// One line for the operator: "replaced the previous outputs in DIR (N files removed: ...)";
// "" when nothing was removed.
std::string ClearedOutputsLine(const std::string& dir, std::size_t removed);

}  // namespace manifold::station
