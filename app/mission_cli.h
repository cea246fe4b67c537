// Shared by `manifold mission` and `manifold demo`: stop signals and the end-of-mission report.
#pragma once

#include <atomic>
#include <string>

#include "station/mission.h"

namespace manifold::app {

// Installs SIGINT/SIGTERM handlers that set the returned flag (the mission then stops the
// robots, writes its outputs and returns).
const std::atomic<bool>* InstallStopSignals();

// The summary printed at the end of a mission.
void PrintMissionSummary(const station::MissionSummary& summary, const std::string& out_dir);

// "out/mission-20261213-121500": a fresh default output folder.
std::string DefaultMissionOutDir();

}  // namespace manifold::app
