// The rules that fail a criterion whose input a set never reads (set_interface.hpp), on
// interfaces written as raster_gl::interfaceText writes them.
#include "truelight/grading/set_interface.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "truelight/grading/criteria.hpp"

namespace truelight::grading {
namespace {

// The project's set: everything read.
SetInterface complete() {
  return {{"phong", parseProgramReads("uniform mvp mat4\nuniform view mat4\nuniform modelView "
                                      "mat4\nuniform normalMatrix mat3\nuniform nSpotLights "
                                      "int\nuniform diffuseSampler sampler2D\nblock "
                                      "MaterialBlock\nblock LightingBlock\n")},
          {"edge", parseProgramReads("uniform mvp mat4\n")},
          {"sky", parseProgramReads("uniform mvp mat4\nuniform skybox samplerCube\n")}};
}

std::map<std::string, std::string> missing(const SetInterface& set) {
  std::map<std::string, std::string> out;
  for (const MissingInput& m : missingInputs(set)) out[m.criterion] += m.reason + "|";
  return out;
}

TEST(SetInterfaceTest, ParsesTheInterfaceTextAndRefusesOtherLines) {
  const ProgramReads reads = parseProgramReads("uniform tex sampler2D\nblock LightingBlock\n\n");
  EXPECT_TRUE(reads.readsType("sampler2D"));
  EXPECT_FALSE(reads.readsType("samplerCube"));
  EXPECT_TRUE(reads.readsUniform("tex"));
  EXPECT_TRUE(reads.readsBlock("LightingBlock"));
  EXPECT_FALSE(reads.readsBlock("MaterialBlock"));
  EXPECT_THROW(parseProgramReads("uniform tex\n"), std::invalid_argument);
  EXPECT_THROW(parseProgramReads("attribute 2\n"), std::invalid_argument);
  EXPECT_THROW(parseProgramReads("block A B\n"), std::invalid_argument);
}

TEST(SetInterfaceTest, ACompleteSetOrOneWithoutOptionalUniformsMissesNothing) {
  EXPECT_TRUE(missingInputs(complete()).empty());
  SetInterface set = complete();
  // The normal matrix computed in the shader, a loop over every slot, no global ambient.
  for (const char* optional : {"normalMatrix", "nSpotLights", "modelView", "globalAmbient"}) {
    set["phong"].uniforms.erase(optional);
  }
  EXPECT_TRUE(missingInputs(set).empty());
}

TEST(SetInterfaceTest, EachMissingInputFailsTheCriteriaThatRestOnIt) {
  SetInterface set = complete();
  set["phong"].uniforms.erase("diffuseSampler");
  auto m = missing(set);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m["E15"], "phong reads no sampler2D: the diffuse texture is never sampled|");

  set = complete();
  set["phong"].blocks.erase("LightingBlock");
  m = missing(set);
  EXPECT_EQ(m.size(), 5u);
  for (const char* id : {"E10", "E11", "E12", "E13", "E16"}) {
    EXPECT_EQ(m[id], "phong never reads LightingBlock: no light is computed|") << id;
  }

  set = complete();
  set["phong"].uniforms.erase("view");
  m = missing(set);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m["E12"].find("never reads view"), std::string::npos);

  set = complete();
  set["phong"].blocks.erase("MaterialBlock");
  set["phong"].uniforms.erase("diffuseSampler");
  m = missing(set);
  EXPECT_EQ(m.size(), 3u);  // E14, E15, and E17: nothing per object
  EXPECT_NE(m["E17"].find("nothing sent per object"), std::string::npos);

  set = complete();
  set["sky"].uniforms.erase("skybox");
  set["edge"].uniforms.erase("mvp");
  m = missing(set);
  EXPECT_EQ(m.size(), 2u);
  EXPECT_NE(m["SKY"].find("no samplerCube"), std::string::npos);
  EXPECT_NE(m["E6"].find("edge never reads mvp"), std::string::npos);
}

TEST(SetInterfaceTest, TheStarterFailsEveryCriterionOfPhongForOneReason) {
  SetInterface set = complete();
  set["phong"] = parseProgramReads("uniform mvp mat4\n");
  auto m = missing(set);
  EXPECT_EQ(m.size(), 9u);
  for (const char* id : {"E5", "E10", "E11", "E12", "E13", "E14", "E15", "E16", "E17"}) {
    EXPECT_NE(m[id].find("its colour depends on nothing truelight sends"), std::string::npos) << id;
    EXPECT_EQ(m[id].find('|'), m[id].size() - 1) << id << ": one reason";
  }
  // A program the probes never drew is not judged.
  set.erase("sky");
  EXPECT_EQ(missing(set).count("SKY"), 0u);
}

TEST(SetInterfaceTest, AMissingInputFailsItsCriterionKeepingWhatTheProbesSaid) {
  std::vector<CriterionVerdict> verdicts(3);
  verdicts[0] = {"E15", Verdict::Pass, "texture-white passes", "texture-white", "", {}};
  verdicts[1] = {"E14",       Verdict::Fail,    "materials fails: stale-material",
                 "materials", "stale-material", {}};
  verdicts[2] = {"E10", Verdict::CannotJudge, "no probe of this set shows it", "", "", {}};
  applyMissingInputs(verdicts, {{"E15", "no texture"}, {"E14", "a"}, {"E14", "b"}});
  EXPECT_EQ(verdicts[0].verdict, Verdict::Fail);
  EXPECT_EQ(verdicts[0].reason, "not implemented: no texture");
  EXPECT_EQ(verdicts[0].probe, "");
  ASSERT_EQ(verdicts[0].notes.size(), 1u);
  EXPECT_EQ(verdicts[0].notes[0], "pass: texture-white passes");
  EXPECT_EQ(verdicts[1].reason, "not implemented: a; b");
  EXPECT_EQ(verdicts[1].cause, "stale-material");  // the probes' cause kept
  EXPECT_EQ(verdicts[1].probe, "materials");
  EXPECT_EQ(verdicts[2].verdict, Verdict::CannotJudge);  // nothing missing: untouched
}

}  // namespace
}  // namespace truelight::grading
