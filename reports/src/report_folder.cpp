#include "truelight/reports/report_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "truelight/images/layered_image.hpp"

namespace truelight::reports {

namespace fs = std::filesystem;

ReportFolder::ReportFolder(fs::path dir) : dir_(std::move(dir)) {
  checkOutputDir(dir_);
}

void ReportFolder::make() {
  if (made_) return;
  prepareOutputDir(dir_);
  for (const char* name : {"report.json", "junit.xml", "index.html"}) {
    // unlink: a link there is removed, not what it names.
    if (unlink((dir_ / name).c_str()) != 0 && errno != ENOENT) {
      throw images::ImageIoError((dir_ / name).string() + ": cannot remove the earlier report: " +
                                 std::generic_category().message(errno));
    }
  }
  made_ = true;
}

void ReportFolder::writeView(ViewResult& view) {
  make();
  view.name = stems_.claim(view.name);
  // A view that could not be judged has no images to write; the report says why.
  if (!view.error.empty()) return;
  writeViewFiles(dir_, view, provenance_);
}

void ReportFolder::writeReport(const std::vector<ViewResult>& views, const Thresholds& thresholds,
                               const std::string& title, const SweepSection& sweep) {
  make();
  reports::writeReport(dir_, views, thresholds, title, sweep, started_, provenance_);
}

}  // namespace truelight::reports
