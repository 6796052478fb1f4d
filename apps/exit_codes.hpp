// The truelight command's exit codes: CI systems rely on them.
#pragma once

namespace truelight::apps {

enum ExitCode : int {
  kExitSuccess = 0,
  kExitComparisonFailed = 1,  // the lighting is wrong (check, gate)
  kExitBadInput = 2,          // a malformed scene, a missing file, a bad option
  kExitEnvironment = 3,       // this machine cannot render (no EGL display, no GL 3.3 core)
};

}  // namespace truelight::apps
