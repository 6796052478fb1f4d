// Strict JSON for truelight's own input files (suites, thresholds, sweep configurations): one
// value and nothing after it, no duplicate key (nlohmann would keep the last one silently), no
// nesting deeper than kMaxJsonDepth (merge patching and copying recurse), and every problem
// reported as "FILE:LINE:COLUMN: /pointer: problem" (syntax) or "FILE: /pointer: problem".
#pragma once

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "truelight/files/bounded_read.hpp"

namespace truelight::files {

inline constexpr int kMaxJsonDepth = 64;

nlohmann::json parseStrictJson(const std::string& text, const std::string& file);

// Where and why strict parsing stopped, for callers that word their own errors (the scene
// loader). `pointer` "" is the root.
struct StrictJsonProblem {
  std::string lineColumn;  // "LINE:COLUMN" of a syntax error, "" for the others
  std::string pointer;
  std::string problem;
  int syntaxErrorId = 0;  // nlohmann's parse error id (406: a number out of range), else 0
};

// The strict parse behind parseStrictJson into `root`, for nlohmann::json and
// nlohmann::ordered_json: nothing where the text is one valid value, else the problem.
template <class BasicJson>
std::optional<StrictJsonProblem> parseStrictDom(const std::string& text, BasicJson& root);
extern template std::optional<StrictJsonProblem> parseStrictDom(const std::string&,
                                                                nlohmann::json&);
extern template std::optional<StrictJsonProblem> parseStrictDom(const std::string&,
                                                                nlohmann::ordered_json&);

// readBoundedFile (within `limit`, by default maxJsonBytes()) then parseStrictJson.
nlohmann::json readStrictJsonFile(const std::filesystem::path& file, const std::string& what);
nlohmann::json readStrictJsonFile(const std::filesystem::path& file, const std::string& what,
                                  std::size_t limit);

// RFC 6901: "~" -> "~0", "/" -> "~1".
std::string pointerToken(std::string_view key);

// The problem with a key that is not among `allowed`: 'unknown key "camera" (did you mean
// "cameras"?); allowed: scene, variants, cameras'. The suggestion is the allowed key at the
// fewest edits (at most 2, or the same but for case), where there is one.
std::string unknownKeyProblem(std::string_view key,
                              std::initializer_list<std::string_view> allowed);

// Throws InputFileError "FILE: POINTER/KEY: <unknownKeyProblem>" for the first key of `object`
// not in `allowed` (an object is required; pointer "" is the root).
void refuseUnknownKeys(const nlohmann::json& object, const std::string& pointer,
                       std::initializer_list<std::string_view> allowed, const std::string& file);

}  // namespace truelight::files
