// The submissions of one `truelight grade` run: their names and order (the shard rule rests on
// it), and the extraction of each one's shader set into a private folder.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "truelight/grading/archive.hpp"

namespace truelight::grading {

// Why a submission cannot be graded (a bad archive, no shader set): its row says it.
class SubmissionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SubmissionInput {
  std::string name;  // unique in the run; a file name ([A-Za-z0-9._-]), used for its folder
  std::filesystem::path path;
  bool archive = false;  // a .zip file (else a folder)
};

// One input per argument (a .zip file or a folder), in the run's order: by name, then path,
// whatever order the arguments came in. Names are the file's stem or the folder's name, other
// characters written '_', "-2", "-3"... added where two would be the same. Throws
// SubmissionError for an argument that is neither a folder nor a .zip file.
std::vector<SubmissionInput> listSubmissions(const std::vector<std::string>& arguments);

// "K/N" with 1 <= K <= N; false for anything else.
bool parseShard(const std::string& text, int& k, int& n);

// The shard K of N (1 <= K <= N): the inputs whose position i in the run's order has
// i mod N == K - 1.
std::vector<SubmissionInput> shardOf(const std::vector<SubmissionInput>& all, int k, int n);

struct PreparedSubmission {
  std::filesystem::path shaderDir;  // the copied shader set, under the work folder
  std::string folder;               // where in the submission it was found ("" : the top)
  std::string note;                 // other candidate folders, and why they were left aside
};

// Finds the shader set (shader_folder.hpp's rule) and copies it (only those files) into
// workDir, which must be an empty private folder. A folder's tree is walked without following
// links, and its files read under the same limits as an archive's entries. Throws
// SubmissionError naming the submission (and the archive's entry) when it cannot be graded.
PreparedSubmission prepareSubmission(const SubmissionInput& input,
                                     const std::filesystem::path& workDir,
                                     const ArchiveLimits& limits = {});

}  // namespace truelight::grading
