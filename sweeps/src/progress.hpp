// The sweep's progress on stderr: a bar redrawn in place ('\r') where stderr is a terminal;
// elsewhere (a CI log, a file) one plain line each time another tenth of the work is done or 10 s
// have passed since the last line, so that a log holds at most about 10 + seconds / 10 lines and
// never a '\r'. `--quiet` turns both off.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace truelight::sweeps {

class Progress {
 public:
  enum class Style { kNone, kBar, kLines };
  // The style for stderr: kNone where !enabled, kBar where stderr is a terminal, else kLines.
  static Style styleForStderr(bool enabled);

  Progress(int total, Style style, std::ostream& out);
  // `done` of the total finished, `what` starting now.
  void show(int done, const std::string& what);
  // The last frame (or line) and its line feed.
  void finish(int done, const std::string& what);
  // Ends the bar's line where the sweep stops on an error (the error's message follows).
  void abandon();

 private:
  using Clock = std::chrono::steady_clock;
  std::string status(int done) const;

  int total_;
  Style style_;
  std::ostream& out_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point lastLine_ = start_;
  int lastTenth_ = -1;
};

}  // namespace truelight::sweeps
