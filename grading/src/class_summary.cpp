#include "truelight/grading/class_summary.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "output_files.hpp"
#include "truelight/grading/criteria.hpp"

namespace truelight::grading {

namespace {

using detail::escapeHtml;
using nlohmann::json;

std::string cssClass(Verdict v) {
  return v == Verdict::Pass ? "pass" : v == Verdict::Fail ? "fail" : "cannot-judge";
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string shardText(const ClassSummary& s) {
  if (s.shards.size() > 1) return "shards 1-" + std::to_string(s.shardN) + " merged";
  return "shard " + std::to_string(s.shardK) + "/" + std::to_string(s.shardN);
}

std::string html(const ClassSummary& s) {
  std::ostringstream h;
  h << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>truelight grade: "
       "class summary</title><style>"
    << detail::gradingStyle() << "</style></head><body>\n<h1>Class summary</h1>\n<p id=\"about\">"
    << s.rows.size() << " submission(s) (" << escapeHtml(shardText(s)) << " of " << s.run.size()
    << "), graded by truelight " << escapeHtml(s.truelight)
    << ". Each cell links to the probe that decided it.</p>\n<table id=\"summary\"><tr><th>"
       "submission</th><th>specular</th>";
  for (const Criterion& c : criteria()) {
    h << "<th title=\"" << escapeHtml(c.title) << "\">" << escapeHtml(c.id) << "</th>";
  }
  h << "</tr>\n";
  for (const SummaryRow& r : s.rows) {
    h << "<tr id=\"row-" << escapeHtml(r.name) << "\"><td><a href=\"" << escapeHtml(r.report)
      << "\">" << escapeHtml(r.name) << "</a></td>";
    if (!r.graded) {
      h << "<td class=\"not-graded\" colspan=\"" << criteria().size() + 1 << "\"><a href=\""
        << escapeHtml(r.report) << "\">not graded: " << escapeHtml(r.problem) << "</a></td></tr>\n";
      continue;
    }
    h << "<td>" << escapeHtml(r.specularModel) << "</td>";
    for (const SummaryCell& c : r.cells) {
      h << "<td class=\"" << cssClass(c.verdict) << "\" title=\"" << escapeHtml(c.reason)
        << "\"><a href=\"" << escapeHtml(c.link) << "\">" << escapeHtml(verdictName(c.verdict))
        << "</a></td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n<h2>Criteria</h2>\n<table id=\"criteria\">";
  for (const Criterion& c : criteria()) {
    h << "<tr><td>" << escapeHtml(c.id) << "</td><td>" << escapeHtml(c.title)
      << "</td><td><blockquote lang=\"fr\">" << escapeHtml(c.statement)
      << "</blockquote></td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  return h.str();
}

std::string csv(const ClassSummary& s) {
  std::ostringstream c;
  c << "submission,graded,problem,specular";
  for (const Criterion& k : criteria()) c << "," << k.id;
  c << ",report\n";
  for (const SummaryRow& r : s.rows) {
    c << csvField(r.name) << "," << (r.graded ? "yes" : "no") << "," << csvField(r.problem) << ","
      << csvField(r.specularModel);
    for (std::size_t i = 0; i < criteria().size(); ++i) {
      c << "," << (r.graded && i < r.cells.size() ? verdictName(r.cells[i].verdict) : "");
    }
    c << "," << csvField(r.report) << "\n";
  }
  return c.str();
}

json toJson(const ClassSummary& s) {
  json j = {{"schema", kSummarySchema}, {"truelight", s.truelight},
            {"probeSet", s.probeSet},   {"shard", {{"k", s.shardK}, {"n", s.shardN}}},
            {"shards", s.shards},       {"run", s.run}};
  j["criteria"] = json::array();
  for (const Criterion& c : criteria()) {
    j["criteria"].push_back({{"id", c.id}, {"title", c.title}, {"statement", c.statement}});
  }
  j["rows"] = json::array();
  for (const SummaryRow& r : s.rows) {
    json row = {{"name", r.name},       {"source", r.source}, {"graded", r.graded},
                {"problem", r.problem}, {"report", r.report}, {"specularModel", r.specularModel}};
    row["cells"] = json::array();
    for (const SummaryCell& c : r.cells) {
      row["cells"].push_back({{"id", c.id},
                              {"verdict", verdictName(c.verdict)},
                              {"reason", c.reason},
                              {"link", c.link}});
    }
    j["rows"].push_back(std::move(row));
  }
  return j;
}

// Reads a member with the type asked, or throws naming the file and the member.
template <typename T>
T member(const json& j, const char* key, const std::string& where) {
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw SummaryError(where + "/" + key + ": missing or of the wrong type");
  }
}

}  // namespace

SummaryRow summaryRowOf(const SubmissionResult& result) {
  SummaryRow row;
  row.name = result.name;
  row.source = result.source;
  row.graded = result.graded;
  row.problem = result.problem;
  row.report = result.name + "/index.html";
  row.specularModel = result.specularModel;
  for (const CriterionVerdict& v : result.criteria) {
    row.cells.push_back({v.id, v.verdict, v.reason, evidenceLink(result, v)});
  }
  return row;
}

bool failsAny(const SummaryRow& row, const std::vector<std::string>& ids) {
  return std::any_of(row.cells.begin(), row.cells.end(), [&](const SummaryCell& c) {
    return c.verdict == Verdict::Fail && std::find(ids.begin(), ids.end(), c.id) != ids.end();
  });
}

void writeClassSummary(const std::filesystem::path& dir, const ClassSummary& summary) {
  detail::writeFileAtomically(dir / "summary.json", toJson(summary).dump(2) + "\n");
  detail::writeFileAtomically(dir / "summary.csv", csv(summary));
  detail::writeFileAtomically(dir / "index.html", html(summary));
}

ClassSummary readClassSummary(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "summary.json";
  std::ifstream in(file);
  if (!in) throw SummaryError(file.string() + ": cannot be read (not a `truelight grade` folder)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw SummaryError(file.string() + ": not JSON: " + e.what());
  }
  const std::string where = file.string() + ": ";
  if (!j.is_object() || j.value("schema", "") != kSummarySchema) {
    throw SummaryError(where + "/schema: expected \"" + kSummarySchema + "\"");
  }
  ClassSummary s;
  s.truelight = member<std::string>(j, "truelight", where);
  s.probeSet = member<std::string>(j, "probeSet", where);
  const json shard = member<json>(j, "shard", where);
  s.shardK = member<int>(shard, "k", where + "/shard");
  s.shardN = member<int>(shard, "n", where + "/shard");
  s.shards = member<std::vector<int>>(j, "shards", where);
  s.run = member<std::vector<std::string>>(j, "run", where);
  for (const json& r : member<json>(j, "rows", where)) {
    SummaryRow row;
    const std::string at = where + "/rows/" + std::to_string(s.rows.size());
    row.name = member<std::string>(r, "name", at);
    row.source = member<std::string>(r, "source", at);
    row.graded = member<bool>(r, "graded", at);
    row.problem = member<std::string>(r, "problem", at);
    row.report = member<std::string>(r, "report", at);
    row.specularModel = member<std::string>(r, "specularModel", at);
    for (const json& c : member<json>(r, "cells", at)) {
      SummaryCell cell;
      cell.id = member<std::string>(c, "id", at + "/cells");
      try {
        cell.verdict = parseVerdict(member<std::string>(c, "verdict", at + "/cells"));
      } catch (const std::invalid_argument& e) {
        throw SummaryError(at + "/cells: " + e.what());
      }
      cell.reason = member<std::string>(c, "reason", at + "/cells");
      cell.link = member<std::string>(c, "link", at + "/cells");
      row.cells.push_back(std::move(cell));
    }
    s.rows.push_back(std::move(row));
  }
  return s;
}

ClassSummary mergeSummaries(const std::vector<ClassSummary>& shards,
                            const std::vector<std::filesystem::path>& dirs) {
  if (shards.empty()) throw SummaryError("--merge: no shard folder given");
  const ClassSummary& first = shards.front();
  const auto name = [&](std::size_t i) { return dirs.size() > i ? dirs[i].string() : "shard"; };
  std::set<int> seenShards;
  std::map<std::string, std::string> owner;  // submission -> the folder that graded it
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const ClassSummary& s = shards[i];
    const auto differs = [&](const std::string& what) {
      throw SummaryError("--merge: " + name(i) + " and " + name(0) +
                         " are not shards of one run (" + what + " differ)");
    };
    if (s.truelight != first.truelight) differs("the truelight builds");
    if (s.probeSet != first.probeSet) differs("the probe sets");
    if (s.shardN != first.shardN) differs("the shard counts");
    if (s.run != first.run) differs("the submission lists");
    for (const int k : s.shards) {
      if (!seenShards.insert(k).second) {
        throw SummaryError("--merge: shard " + std::to_string(k) + "/" + std::to_string(s.shardN) +
                           " is given twice (" + name(i) + ")");
      }
    }
    for (const SummaryRow& r : s.rows) {
      if (std::find(first.run.begin(), first.run.end(), r.name) == first.run.end()) {
        throw SummaryError("--merge: " + name(i) + " grades " + r.name +
                           ", which is not in the run's list");
      }
      if (const auto [it, inserted] = owner.emplace(r.name, name(i)); !inserted) {
        throw SummaryError("--merge: " + r.name + " is graded in both " + it->second + " and " +
                           name(i) + ": overlapping shards");
      }
    }
  }
  std::string missing;
  for (int k = 1; k <= first.shardN; ++k) {
    if (seenShards.count(k) == 0) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (!missing.empty()) {
    throw SummaryError("--merge: shard(s) " + missing + " of " + std::to_string(first.shardN) +
                       " missing");
  }
  ClassSummary merged = first;
  merged.shardK = 1;
  merged.shards.assign(seenShards.begin(), seenShards.end());
  merged.rows.clear();
  for (const std::string& n : first.run) {
    for (const ClassSummary& s : shards) {
      for (const SummaryRow& r : s.rows) {
        if (r.name == n) merged.rows.push_back(r);
      }
    }
  }
  if (merged.rows.size() != first.run.size()) {
    throw SummaryError("--merge: the shards grade " + std::to_string(merged.rows.size()) +
                       " of the " + std::to_string(first.run.size()) + " submissions of the run");
  }
  return merged;
}

ClassSummary mergeShardFolders(const std::vector<std::filesystem::path>& dirs,
                               const std::filesystem::path& out) {
  std::vector<ClassSummary> shards;
  for (const auto& dir : dirs) shards.push_back(readClassSummary(dir));
  const ClassSummary merged = mergeSummaries(shards, dirs);
  std::filesystem::create_directories(out);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    for (const SummaryRow& r : shards[i].rows) {
      const std::filesystem::path from = dirs[i] / r.name, to = out / r.name;
      if (std::filesystem::equivalent(dirs[i], out)) continue;
      if (std::filesystem::exists(to)) {
        throw SummaryError("--merge: " + to.string() + " exists already; merge into a new folder");
      }
      std::filesystem::copy(from, to, std::filesystem::copy_options::recursive);
    }
  }
  writeClassSummary(out, merged);
  return merged;
}

}  // namespace truelight::grading
