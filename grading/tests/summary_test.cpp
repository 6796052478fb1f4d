// The class summary: written and read back, its CSV, and the merge rules for shards.
#include "truelight/grading/class_summary.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "truelight/grading/criteria.hpp"
#include "truelight/grading/temp_dir.hpp"

namespace truelight::grading {
namespace {

SubmissionResult graded(const std::string& name, Verdict e10) {
  SubmissionResult r;
  r.name = name;
  r.source = "class/" + name + ".zip";
  r.graded = true;
  r.specularModel = "Phong";
  for (const Criterion& c : criteria()) {
    CriterionVerdict v;
    v.id = c.id;
    v.verdict = v.id == "E10" ? e10 : Verdict::Pass;
    v.reason = "because, \"quoted\"";
    v.probe = "sun-diffuse";
    r.criteria.push_back(v);
  }
  return r;
}

ClassSummary shard(int k, int n, const std::vector<std::string>& run) {
  ClassSummary s;
  s.truelight = "0.1.0+abc";
  s.probeSet = "p";
  s.shardK = k;
  s.shardN = n;
  s.shards = {k};
  s.run = run;
  for (std::size_t i = 0; i < run.size(); ++i) {
    if (static_cast<int>(i % n) == k - 1)
      s.rows.push_back(summaryRowOf(graded(run[i], Verdict::Fail)));
  }
  return s;
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SummaryTest, RoundTripsThroughItsJsonAndWritesCsvAndHtml) {
  TempDir dir;
  ClassSummary s = shard(1, 1, {"a", "b"});
  SubmissionResult bad;
  bad.name = "c";
  bad.source = "c.zip";
  bad.problem = "c.zip: entry ../x: a '..' component";
  s.run.push_back("c");
  s.rows.push_back(summaryRowOf(bad));
  writeClassSummary(dir.path(), s);
  const ClassSummary back = readClassSummary(dir.path());
  ASSERT_EQ(back.rows.size(), 3u);
  EXPECT_EQ(back.rows[0].cells[4].id, "E10");
  EXPECT_EQ(back.rows[0].cells[4].verdict, Verdict::Fail);
  EXPECT_EQ(back.rows[0].cells[4].link, "a/index.html#probe-sun-diffuse");
  EXPECT_FALSE(back.rows[2].graded);
  const std::string csv = readText(dir.path() / "summary.csv");
  EXPECT_NE(csv.find("a,yes,,Phong,pass,pass,pass,pass,fail,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("c,no,c.zip: entry ../x: a '..' component,"), std::string::npos) << csv;
  const std::string html = readText(dir.path() / "index.html");
  EXPECT_NE(html.find("href=\"a/index.html#probe-sun-diffuse\""), std::string::npos);
  EXPECT_NE(html.find("not graded: c.zip: entry ../x: a &#39;..&#39; component"),
            std::string::npos);
  std::ofstream(dir.path() / "summary.json") << "{\"schema\": \"truelight-grade-summary/1\"}";
  EXPECT_THROW(readClassSummary(dir.path()), SummaryError);
}

TEST(SummaryTest, RequireFailsOnAFailOnly) {
  SubmissionResult r = graded("a", Verdict::Fail);
  r.criteria[5].verdict = Verdict::CannotJudge;  // E11
  const SummaryRow row = summaryRowOf(r);
  EXPECT_TRUE(failsAny(row, {"E10"}));
  EXPECT_FALSE(failsAny(row, {"E11", "E12"}));
  EXPECT_FALSE(failsAny(row, {}));
}

TEST(SummaryTest, MergesShardsInTheRunsOrder) {
  const std::vector<std::string> run = {"a", "b", "c", "d", "e"};
  const ClassSummary merged = mergeSummaries({shard(2, 2, run), shard(1, 2, run)}, {"s2", "s1"});
  ASSERT_EQ(merged.rows.size(), 5u);
  for (std::size_t i = 0; i < run.size(); ++i) EXPECT_EQ(merged.rows[i].name, run[i]);
  EXPECT_EQ(merged.shards, (std::vector<int>{1, 2}));
}

std::string mergeError(const std::vector<ClassSummary>& shards) {
  try {
    mergeSummaries(shards, {"s1", "s2"});
  } catch (const SummaryError& e) {
    return e.what();
  }
  return "";
}

TEST(SummaryTest, RefusesShardsThatDoNotFit) {
  const std::vector<std::string> run = {"a", "b", "c"};
  EXPECT_NE(mergeError({shard(1, 2, run), shard(1, 2, run)}).find("shard 1/2 is given twice"),
            std::string::npos);
  EXPECT_NE(mergeError({shard(1, 2, run)}).find("shard(s) 2 of 2 missing"), std::string::npos);
  ClassSummary other = shard(2, 2, run);
  other.probeSet = "q";
  EXPECT_NE(mergeError({shard(1, 2, run), other}).find("the probe sets differ"), std::string::npos);
  other = shard(2, 2, {"a", "b", "x"});
  EXPECT_NE(mergeError({shard(1, 2, run), other}).find("the submission lists differ"),
            std::string::npos);
  other = shard(2, 2, run);
  other.rows.push_back(summaryRowOf(graded("a", Verdict::Pass)));
  EXPECT_NE(mergeError({shard(1, 2, run), other}).find("a is graded in both s1 and s2"),
            std::string::npos);
}

}  // namespace
}  // namespace truelight::grading
