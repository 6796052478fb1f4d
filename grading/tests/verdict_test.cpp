// The verdict rules (verdict.hpp) on hand-made probe outcomes, and the criteria table against
// the statement's own text.
#include "truelight/grading/verdict.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "truelight/grading/criteria.hpp"

namespace truelight::grading {
namespace {

using Status = ProbeOutcome::Status;

ProbeSet probes() {
  ProbeSet set;
  set.probes = {{"diffuse", "s", "default", "", {"E10"}, {"E12"}, ""},
                {"spot", "s", "default", "", {"E11"}, {"E12"}, ""},
                {"space", "s", "default", "", {"E12"}, {"E10", "E11"}, ""},
                {"street", "s", "default", "", {}, {"E10", "E11", "E16"}, ""}};
  return set;
}

ProbeOutcome outcome(const std::string& probe, Status status, const std::string& cause = "",
                     bool alone = false) {
  ProbeOutcome o;
  o.probe = probe;
  o.status = status;
  o.cause = cause;
  o.causeAlone = alone;
  o.stableMax = status == Status::Fail ? 0.3 : 1e-6;
  o.stableMaxError = 1e-3;
  o.unstableMaxFraction = 0.01;
  if (status == Status::NotRun) o.reason = "the shaders hold 8 spots, this needs 9";
  return o;
}

std::map<std::string, Verdict> verdicts(const std::vector<ProbeOutcome>& outcomes) {
  std::map<std::string, Verdict> out;
  for (const CriterionVerdict& v : judgeCriteria(probes(), outcomes)) out[v.id] = v.verdict;
  return out;
}

TEST(VerdictTest, AllProbesPassingPassTheirCriteriaOnly) {
  auto v = verdicts({outcome("diffuse", Status::Pass), outcome("spot", Status::Pass),
                     outcome("space", Status::Pass), outcome("street", Status::Pass)});
  EXPECT_EQ(v["E10"], Verdict::Pass);
  EXPECT_EQ(v["E11"], Verdict::Pass);
  EXPECT_EQ(v["E12"], Verdict::Pass);
  EXPECT_EQ(v["E16"], Verdict::Pass);
  EXPECT_EQ(v["E5"], Verdict::CannotJudge);  // no probe shows it
  EXPECT_EQ(judgeCriteria(probes(), {})[0].reason, "no probe of this set shows it");
}

TEST(VerdictTest, ACauseFailsItsCriterionAndAnExactExplanationClearsTheOthers) {
  const auto v = verdicts({outcome("diffuse", Status::Pass),
                           outcome("spot", Status::Fail, "no-attenuation", true),
                           outcome("space", Status::Fail, "no-attenuation", true),
                           outcome("street", Status::Fail, "no-attenuation", false)});
  EXPECT_EQ(v.at("E11"), Verdict::Fail);
  EXPECT_EQ(v.at("E12"), Verdict::Pass);  // space is the reference rendered with the cause
  EXPECT_EQ(v.at("E10"), Verdict::Pass);
  // street's failure, not explained exactly, hides E16: nothing else shows it.
  EXPECT_EQ(v.at("E16"), Verdict::CannotJudge);
  const auto all = judgeCriteria(probes(), {outcome("spot", Status::Fail, "no-attenuation", true)});
  const auto e11 =
      std::find_if(all.begin(), all.end(), [](const auto& c) { return c.id == "E11"; });
  EXPECT_EQ(e11->cause, "no-attenuation");
  EXPECT_EQ(e11->probe, "spot");
  EXPECT_NE(e11->reason.find("which breaks E11"), std::string::npos) << e11->reason;
}

TEST(VerdictTest, AnUnexplainedFailureFailsWhatTheProbeJudgesUnlessAnotherCauseBlursIt) {
  auto v = verdicts({outcome("diffuse", Status::Fail), outcome("spot", Status::Pass),
                     outcome("space", Status::Pass)});
  EXPECT_EQ(v["E10"], Verdict::Fail);
  EXPECT_EQ(v["E12"], Verdict::Pass);  // diffuse only shows E12; space judges it and passes
  // The same failure, while E12 fails through a named cause elsewhere: diffuse cannot tell.
  v = verdicts({outcome("diffuse", Status::Fail), outcome("spot", Status::Pass),
                outcome("space", Status::Fail, "observer-world", false)});
  EXPECT_EQ(v["E12"], Verdict::Fail);
  EXPECT_EQ(v["E10"], Verdict::CannotJudge);
}

TEST(VerdictTest, AnApproximateCauseOutsideWhatTheProbeShowsCountsAsUnexplained) {
  // spot's failure put on the outline heuristic (E6), which spot does not show, not exactly.
  auto v = verdicts({outcome("spot", Status::Fail, "outline", false)});
  EXPECT_EQ(v["E11"], Verdict::Fail);
  EXPECT_EQ(v["E6"], Verdict::CannotJudge);
  const auto all = judgeCriteria(probes(), {outcome("spot", Status::Fail, "outline", false)});
  EXPECT_EQ(all[1].id, "E6");
  EXPECT_EQ(all[1].reason, "no probe of this set shows it");
  // The same cause rendering the image exactly is believed.
  v = verdicts({outcome("spot", Status::Fail, "stale-material", true)});
  EXPECT_EQ(v["E17"], Verdict::Fail);
  EXPECT_EQ(v["E11"], Verdict::Pass);
}

TEST(VerdictTest, CausesThatTieLeaveTheCriteriaTheyDisagreeOnUndecided) {
  // street's spots vanish: lights-ignore-parent (E16) and opening-angle-radians (E11) render it
  // alike. Neither E11 nor E16 is failed by it; E10, which it also shows, passes (exact).
  ProbeOutcome street = outcome("street", Status::Fail, "lights-ignore-parent", true);
  street.candidates = {"lights-ignore-parent", "opening-angle-radians", "no-cel"};
  street.residuals = {1e-8, 1e-8, 0.2};
  auto all = judgeCriteria(probes(), {street});
  std::map<std::string, CriterionVerdict> v;
  for (const auto& c : all) v[c.id] = c;
  EXPECT_EQ(v["E16"].verdict, Verdict::CannotJudge);
  EXPECT_NE(v["E16"].reason.find("lights-ignore-parent or opening-angle-radians explain alike"),
            std::string::npos)
      << v["E16"].reason;
  EXPECT_EQ(v["E11"].verdict, Verdict::CannotJudge);
  EXPECT_EQ(v["E10"].verdict, Verdict::Pass);
  // Without the tie, the cause is believed.
  street.residuals = {1e-8, 0.1, 0.2};
  all = judgeCriteria(probes(), {street});
  EXPECT_EQ(all[std::find_if(all.begin(), all.end(), [](const auto& c) { return c.id == "E16"; }) -
                all.begin()]
                .verdict,
            Verdict::Fail);
}

TEST(VerdictTest, ACauseExactElsewhereIsPreferredToAnApproximateOne) {
  // space fails approximately on the outline heuristic, but its ranking holds stale-material,
  // which renders diffuse exactly: the one mistake is blamed, and E6 is not failed.
  ProbeOutcome diffuse = outcome("diffuse", Status::Fail, "stale-material", true);
  diffuse.candidates = {"stale-material"};
  diffuse.residuals = {1e-9};
  ProbeOutcome space = outcome("space", Status::Fail, "outline", false);
  space.candidates = {"outline", "stale-material"};
  space.residuals = {0.01, 0.02};
  const auto v = verdicts({diffuse, space, outcome("spot", Status::Pass)});
  EXPECT_EQ(v.at("E17"), Verdict::Fail);
  EXPECT_EQ(v.at("E6"), Verdict::CannotJudge);  // no probe shows it
  EXPECT_EQ(v.at("E12"), Verdict::Pass);        // diffuse is exact: apart from E17, right
  EXPECT_EQ(v.at("E11"), Verdict::Pass);
}

TEST(VerdictTest, AProbeThatCannotRunIsCannotJudgeUnlessAnotherProbeDecides) {
  auto all = judgeCriteria(probes(), {outcome("street", Status::NotRun)});
  const auto e16 =
      std::find_if(all.begin(), all.end(), [](const auto& c) { return c.id == "E16"; });
  EXPECT_EQ(e16->verdict, Verdict::CannotJudge);
  EXPECT_EQ(e16->reason, "street cannot run: the shaders hold 8 spots, this needs 9");
  const auto v = verdicts({outcome("spot", Status::Pass), outcome("street", Status::NotRun)});
  EXPECT_EQ(v.at("E11"), Verdict::Pass);
  all = judgeCriteria(probes(), {outcome("spot", Status::Pass), outcome("street", Status::NotRun)});
  const auto e11 =
      std::find_if(all.begin(), all.end(), [](const auto& c) { return c.id == "E11"; });
  ASSERT_EQ(e11->notes.size(), 1u);
  EXPECT_NE(e11->notes[0].find("8 spots"), std::string::npos);
}

TEST(VerdictTest, TheSpecularReadingIsAVoteOfTheProbesThatFailedPhong) {
  auto o = [](Status s, const char* model) {
    ProbeOutcome x = outcome("diffuse", s);
    x.specularModel = model;
    return x;
  };
  EXPECT_EQ(specularReading({o(Status::Pass, ""), o(Status::Pass, "")}), "Phong");
  EXPECT_EQ(specularReading({o(Status::Pass, ""), o(Status::Pass, "Blinn"),
                             o(Status::Pass, "Blinn"), o(Status::Fail, "Phong")}),
            "Blinn");
  EXPECT_EQ(specularReading({o(Status::Fail, "Phong"), o(Status::Fail, "Blinn")}), "undetermined");
  EXPECT_EQ(specularReading({o(Status::NotRun, "")}), "undetermined");
  EXPECT_EQ(parseCriterionList("E10,,E11"), (std::vector<std::string>{"E10", "E11"}));
  EXPECT_THROW(parseCriterionList("E10,E99"), std::invalid_argument);
}

TEST(VerdictTest, FailAllFailsEveryCriterion) {
  const auto all = failAll("the shaders do not compile: phong.fs.glsl:12: error");
  ASSERT_EQ(all.size(), criteria().size());
  for (const auto& v : all) EXPECT_EQ(v.verdict, Verdict::Fail);
}

TEST(VerdictTest, CausesMapToTheStatementsCriteria) {
  EXPECT_EQ(criteriaBrokenBy("no-attenuation"), std::vector<std::string>{"E11"});
  EXPECT_EQ(criteriaBrokenBy("cel-levels-3"), std::vector<std::string>{"E10"});
  EXPECT_EQ(criteriaBrokenBy("stale-material"), std::vector<std::string>{"E17"});
  EXPECT_EQ(criteriaBrokenBy("glass-order"), std::vector<std::string>{"E5"});
  EXPECT_EQ(criteriaBrokenBy("no-texture+no-cel"), (std::vector<std::string>{"E15", "E10"}));
  EXPECT_TRUE(criteriaBrokenBy("blinn").empty());
  EXPECT_EQ(parseVerdict(verdictName(Verdict::CannotJudge)), Verdict::CannotJudge);
  EXPECT_THROW(parseVerdict("maybe"), std::invalid_argument);
}

// Every sentence the table quotes is the statement's, word for word (shared/seed, beside the
// repository, where the course's statement is kept).
TEST(CriteriaTest, QuotesTheStatementVerbatim) {
  std::string text;
  for (const char* place :
       {"/../shared/seed/tp2-statement-fr.txt", "/../../shared/seed/tp2-statement-fr.txt"}) {
    std::ifstream in(std::string(TRUELIGHT_SOURCE_DIR) + place);
    if (!in) continue;
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
    break;
  }
  if (text.empty()) GTEST_SKIP() << "the statement (shared/seed/tp2-statement-fr.txt) is not here";
  for (const Criterion& c : criteria()) {
    // A quote may join an E-line and a directive: each sentence is looked up on its own.
    std::string quote = c.statement;
    for (const char* cut : {" [1 pt] ", " [4 pts] ", " [0.5 pt] "}) {
      if (const auto at = quote.find(cut); at != std::string::npos) {
        EXPECT_NE(text.find(quote.substr(0, at + std::string(cut).size() - 1)), std::string::npos)
            << c.id << ": " << quote.substr(0, at);
        quote = quote.substr(at + std::string(cut).size());
      }
    }
    EXPECT_NE(text.find(quote), std::string::npos) << c.id << ": " << quote;
  }
}

}  // namespace
}  // namespace truelight::grading
