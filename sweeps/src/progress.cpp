#include "progress.hpp"

#include <unistd.h>

#include <iomanip>
#include <sstream>

namespace truelight::sweeps {

namespace {

constexpr std::chrono::seconds kLineInterval{10};

std::string shortLabel(const std::string& what) {
  return what.size() > 48 ? what.substr(0, 45) + "..." : what;
}

}  // namespace

Progress::Style Progress::styleForStderr(bool enabled) {
  if (!enabled) return Style::kNone;
  return isatty(STDERR_FILENO) == 1 ? Style::kBar : Style::kLines;
}

Progress::Progress(int total, Style style, std::ostream& out)
    : total_(total), style_(style), out_(out) {}

std::string Progress::status(int done) const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  std::ostringstream s;
  s << done << "/" << total_ << " " << static_cast<int>(elapsed) << " s";
  if (done > 0 && done < total_) {
    s << " ~" << static_cast<int>(elapsed / done * (total_ - done)) << " s left";
  }
  return s.str();
}

void Progress::show(int done, const std::string& what) {
  if (style_ == Style::kBar) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
    out_ << "\rsweep [" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] "
         << status(done) << "  " << std::left << std::setw(48) << shortLabel(what) << std::flush;
  } else if (style_ == Style::kLines) {
    const int tenth = total_ > 0 ? done * 10 / total_ : 10;
    const Clock::time_point now = Clock::now();
    if (tenth == lastTenth_ && now - lastLine_ < kLineInterval) return;
    lastTenth_ = tenth;
    lastLine_ = now;
    out_ << "sweep: " << status(done) << ": " << shortLabel(what) << "\n" << std::flush;
  }
}

void Progress::finish(int done, const std::string& what) {
  if (style_ == Style::kBar) {
    show(done, what);
    out_ << "\n" << std::flush;
  } else if (style_ == Style::kLines) {
    out_ << "sweep: " << status(done) << ": " << shortLabel(what) << "\n" << std::flush;
  }
}

void Progress::abandon() {
  if (style_ == Style::kBar) out_ << "\n" << std::flush;
}

}  // namespace truelight::sweeps
