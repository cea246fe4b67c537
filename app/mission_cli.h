// Shared by `manifold mission`, `manifold demo` and `manifold replay`: stop signals, the
// operator's web view (its flags and its start), and the end-of-mission report.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "common/result.h"
#include "config/mission_config.h"
#include "station/mission.h"
#include "station/operator_view.h"

namespace manifold::app {

// Installs SIGINT/SIGTERM handlers that set the returned flag (the mission then stops the
// robots, writes its outputs and returns).
const std::atomic<bool>* InstallStopSignals();
// Set by a second SIGINT/SIGTERM after InstallStopSignals (e.g. Ctrl-C pressed again while the
// mission writes its outputs).
const std::atomic<bool>* SecondStopSignal();
// Says so on stderr and ends the process at once with kExitAborted (std::_Exit).
[[noreturn]] void ExitAfterSecondStopSignal();
// options->abort and on_abort: a second stop signal closes session.log (whole records, on disk)
// and exits at once (station/mission.h).
void AbortOnSecondStopSignal(station::MissionOptions* options);

// The summary printed at the end of a mission.
void PrintMissionSummary(const station::MissionSummary& summary, const std::string& out_dir);

// `--web [HOST:]PORT | off` and `--web-token TOKEN` over `web` (a mission file's section, or the
// defaults): a given port is taken as is (no fallback to another); "off" turns the view off.
// An empty flag changes nothing. Errors name the flag.
Status ApplyWebFlags(const std::string& web_flag, const std::string& token_flag,
                     config::WebConfig* web);

// Starts the operator's view when `web` enables it and prints where it is (with the token to act,
// generated unless given; a bind other than loopback needs it to view, too). Null when off.
Result<std::unique_ptr<station::OperatorView>> StartOperatorView(const config::WebConfig& web);

// "out/mission-20261213-121500": a fresh default output folder.
std::string DefaultMissionOutDir();

}  // namespace manifold::app
