// One submission's grade: what was found, each probe's outcome, each criterion's verdict; and
// its report folder: index.html (a criteria table whose rows link to the probe that decided
// them, then a section per probe with its images, crops, numbers and diagnosis) and grade.json
// (schema "truelight-grade/1").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "truelight/grading/probe_set.hpp"
#include "truelight/grading/verdict.hpp"

namespace truelight::grading {

inline constexpr const char* kGradeSchema = "truelight-grade/1";

struct SubmissionResult {
  std::string name;    // unique in the run: the report's folder under --out
  std::string source;  // the path given on the command line
  bool graded = false;
  std::string problem;       // not graded: why; graded with a compile error: the compiler's message
  std::string folder, note;  // where its shaders were found; other folders left aside
  std::string specularModel;  // the reading the probes found ("Phong", "Blinn", "undetermined")
  std::vector<ProbeOutcome> probes;
  std::vector<CriterionVerdict> criteria;
  double seconds = 0.0;
};

// The anchor of a probe's section in a submission's index.html.
std::string probeAnchor(const std::string& probe);
// "NAME/index.html#probe-P", relative to the class summary's folder: the evidence of a verdict
// (NAME/index.html#criteria where no probe decided it).
std::string evidenceLink(const SubmissionResult& result, const CriterionVerdict& verdict);

// Writes dir/index.html and dir/grade.json (each whole or not at all); dir must exist.
void writeSubmissionReport(const std::filesystem::path& dir, const ProbeSet& set,
                           const SubmissionResult& result);

}  // namespace truelight::grading
