// junit.xml: the run as JUnit XML, valid against reports/junit/junit.xsd (Jenkins' junit-10.xsd
// and Ant's rules, read by GitLab's and GitHub's importers; the schema's comment says which
// rule comes from where). One testsuite; one testcase per view (classname the scene, name
// "variant/camera"): a <failure> where the lighting is wrong, an <error> where the view could not
// be judged (its render failed or timed out), and in system-out the diagnosis and the heat map
// as GitLab's "[[ATTACHMENT|path]]" line.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "truelight/reports/report.hpp"

namespace truelight::reports {

struct JunitRun {
  std::string title;  // the testsuite's name
  std::chrono::system_clock::time_point started;
  std::string hostname;  // empty: junitHostname()
  // The report folder as the command was given it (--out): attachment paths are this folder's
  // files relative to the working directory (junitAttachment).
  std::filesystem::path reportDir;
  Provenance provenance;  // each entry a property (after truelight.version and thresholds.*)
};

// The document: the counts (tests, failures, errors) on testsuites and testsuite, the
// properties truelight.version, thresholds.* and timestamp.zone, then the test cases. Every name
// is escaped (files::escapeMarkup).
std::string junitXml(const std::vector<ViewResult>& views, const Thresholds& thresholds,
                     const JunitRun& run);

// `t` in UTC as Ant's ISO8601_DATETIME_PATTERN: "YYYY-MM-DDTHH:MM:SS", without a timezone.
std::string junitTimestamp(std::chrono::system_clock::time_point t);

// This machine's name (gethostname), or "localhost" where it has none.
std::string junitHostname();

// The path of `file` (in `reportDir`) for an "[[ATTACHMENT|...]]" line: relative to the working
// directory, as GitLab resolves it against the job's ($CI_PROJECT_DIR, where a job starts);
// absolute where the folder is outside the working directory. Empty where the path holds what
// would break the line ('[', ']', '|' or a control character).
std::string junitAttachment(const std::filesystem::path& reportDir, const std::string& file);

}  // namespace truelight::reports
