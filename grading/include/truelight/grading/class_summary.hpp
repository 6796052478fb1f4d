// The class summary of a `truelight grade` run: a table of submissions x criteria (pass, fail,
// cannot judge, or the reason a submission was not graded), each cell linking to the evidence
// that decided it, written as index.html, summary.csv and summary.json (schema
// "truelight-grade-summary/1") in the run's folder. `grade --merge` reads shards' summaries and
// joins them into one.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "truelight/grading/submission_report.hpp"
#include "truelight/grading/verdict.hpp"

namespace truelight::grading {

inline constexpr const char* kSummarySchema = "truelight-grade-summary/1";

struct SummaryCell {
  std::string id;  // the criterion
  Verdict verdict = Verdict::CannotJudge;
  std::string reason;
  std::string link;  // relative to the summary's folder
};

struct SummaryRow {
  std::string name, source;
  bool graded = false;
  std::string problem;
  std::string report;  // NAME/index.html
  std::string specularModel;
  std::vector<SummaryCell> cells;  // criteria() order; empty when not graded
};

struct ClassSummary {
  std::string truelight;  // the build that graded (version and executable digest)
  std::string probeSet;   // the probe set's digest: shards must agree on it
  int shardK = 1, shardN = 1;
  std::vector<int> shards;       // the shards joined (merged summaries), else {K}
  std::vector<std::string> run;  // every submission of the run, all shards, in the run's order
  std::vector<SummaryRow> rows;  // this summary's submissions, in the run's order
};

class SummaryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

SummaryRow summaryRowOf(const SubmissionResult& result);

// Whether one of `ids` fails in the row (`--require`; "cannot judge" is no failure).
bool failsAny(const SummaryRow& row, const std::vector<std::string>& ids);

// Writes index.html, summary.csv and summary.json into dir (each whole or not at all).
void writeClassSummary(const std::filesystem::path& dir, const ClassSummary& summary);

// Reads DIR/summary.json; throws SummaryError naming the file and the member.
ClassSummary readClassSummary(const std::filesystem::path& dir);

// Joins shards of one run: the same truelight build, probe set, shard count and submission list;
// no submission in two shards; every shard present. Throws SummaryError saying which shards do
// not fit and why.
ClassSummary mergeSummaries(const std::vector<ClassSummary>& shards,
                            const std::vector<std::filesystem::path>& dirs);

// Merges the shards' folders into `out`: each submission's report folder copied, then the merged
// summary written. `out` must not hold a submission's folder already.
ClassSummary mergeShardFolders(const std::vector<std::filesystem::path>& dirs,
                               const std::filesystem::path& out);

}  // namespace truelight::grading
