// The folder a report is written into (`check`, `gate`, `compare`): checked before any work, made
// only when its first file is written, so that a command failing before that leaves no folder
// behind. When it is made, the report of an earlier run in it (report.json, junit.xml,
// index.html) is removed, so that a run that fails later never leaves a report describing other
// files; those three are written last. Each view's files get a stem unique in the folder.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "truelight/files/safe_names.hpp"
#include "truelight/reports/report.hpp"

namespace truelight::reports {

class ReportFolder {
 public:
  // checkOutputDir(dir); throws images::ImageIoError. The run's start (junit.xml's timestamp)
  // is taken now: the commands make their folder before any work.
  explicit ReportFolder(std::filesystem::path dir);

  const std::filesystem::path& path() const { return dir_; }

  // What the run was made from: every view's EXR and the report carry it.
  void setProvenance(Provenance provenance) { provenance_ = std::move(provenance); }

  // Makes the folder (the first time only) and removes an earlier run's report files in it.
  void make();

  // make(), then the view's files (writeViewFiles) under view.name, suffixed "-2", "-3"... where
  // a view of this folder has that stem already. A view that could not be judged (view.error)
  // has its stem but no files.
  void writeView(ViewResult& view);

  // make(), then writeReport into the folder.
  void writeReport(const std::vector<ViewResult>& views, const Thresholds& thresholds,
                   const std::string& title, const SweepSection& sweep = {});

 private:
  std::filesystem::path dir_;
  std::chrono::system_clock::time_point started_ = std::chrono::system_clock::now();
  bool made_ = false;
  Provenance provenance_;
  files::UniqueStems stems_;
};

}  // namespace truelight::reports
