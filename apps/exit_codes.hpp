// The truelight command's exit codes: CI systems rely on them.
#pragma once

#include <initializer_list>
#include <string>

namespace truelight::apps {

enum ExitCode : int {
  kExitSuccess = 0,
  kExitComparisonFailed = 1,  // the lighting is wrong (check, compare, gate)
  kExitBadInput = 2,          // a malformed scene, a missing file, a bad option
  kExitEnvironment = 3,    // this machine cannot run it (no EGL display, no GL 3.3 core, no data)
  kExitInterrupted = 130,  // a sweep stopped by Ctrl-C (128 + SIGINT, as shells report it)
};

// The "Exit codes:" section of a help text, listing `codes` only: each subcommand lists the
// codes it can return.
inline std::string exitCodesFooter(std::initializer_list<ExitCode> codes) {
  std::string text = "Exit codes:\n";
  for (const ExitCode code : codes) {
    switch (code) {
      case kExitSuccess:
        text += "  0    success\n";
        break;
      case kExitComparisonFailed:
        text += "  1    the comparison failed: the lighting is wrong\n";
        break;
      case kExitBadInput:
        text += "  2    bad input: a malformed scene, a missing file, a bad option\n";
        break;
      case kExitEnvironment:
        text +=
            "  3    the environment cannot run truelight (no EGL display, no OpenGL 3.3 core, "
            "its data files missing)\n";
        break;
      case kExitInterrupted:
        text += "  130  a sweep interrupted (Ctrl-C): its results.json holds the points measured\n";
        break;
    }
  }
  return text;
}

}  // namespace truelight::apps
