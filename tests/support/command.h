// Test support: a shell command run as a user runs it, its output (stdout and stderr) and exit
// code; for the tests that drive the manifold binary or an independent reader (gdalinfo).
#pragma once

#include <string>

namespace manifold::testing {

struct CommandRun {
  int exit_code = -1;  // -1 when it could not run or did not exit
  std::string out;     // stdout, and stderr unless the command redirects it
};

// Runs `command` with /bin/sh, stderr into stdout ("2>&1" is appended).
CommandRun RunCommand(const std::string& command);

}  // namespace manifold::testing
