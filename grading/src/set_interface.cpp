#include "truelight/grading/set_interface.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "truelight/grading/criteria.hpp"

namespace truelight::grading {

namespace {

// The criteria of what phong draws: the glass, the lighting, the materials, the texture.
const std::vector<std::string> kPhongCriteria = {"E5",  "E10", "E11", "E12", "E13",
                                                 "E14", "E15", "E16", "E17"};

struct Rule {
  std::vector<std::string> criteria;
  std::string reason;
};

// The rules that hold for phong. What phong may lack without failing anything is not here:
// normalMatrix (a set may compute it), nSpotLights (a loop over the whole array sees the unused
// slots off), globalAmbient, modelView (the probes judge what they change).
std::vector<Rule> phongRules(const ProgramReads& phong) {
  std::vector<Rule> rules;
  const bool lights = phong.readsBlock("LightingBlock");
  const bool material = phong.readsBlock("MaterialBlock");
  const bool texture = phong.readsType("sampler2D");
  if (!phong.readsUniform("mvp")) {
    rules.push_back({kPhongCriteria,
                     "phong never reads mvp: the objects are not placed on the "
                     "screen"});
  }
  if (!lights && !material && !texture) {
    rules.push_back({kPhongCriteria,
                     "phong reads none of LightingBlock, MaterialBlock and a sampler2D: its "
                     "colour depends on nothing truelight sends"});
    return rules;
  }
  if (!lights) {
    rules.push_back({{"E10", "E11", "E12", "E13", "E16"},
                     "phong never reads LightingBlock: no light is computed"});
  } else if (!phong.readsUniform("view")) {
    rules.push_back({{"E12"},
                     "phong never reads view: the lights cannot be brought to the camera's "
                     "frame"});
  }
  if (!material) {
    rules.push_back({{"E14"},
                     "phong never reads MaterialBlock: the material's properties are "
                     "not used"});
  }
  if (!texture) {
    rules.push_back({{"E15"}, "phong reads no sampler2D: the diffuse texture is never sampled"});
  }
  if (!material && !texture) {
    rules.push_back({{"E17"},
                     "phong reads neither MaterialBlock nor a sampler2D: nothing sent "
                     "per object reaches the shaders"});
  }
  return rules;
}

std::vector<Rule> rulesFor(const SetInterface& set) {
  std::vector<Rule> rules;
  if (const auto phong = set.find("phong"); phong != set.end()) rules = phongRules(phong->second);
  if (const auto edge = set.find("edge"); edge != set.end() && !edge->second.readsUniform("mvp")) {
    rules.push_back({{"E6"}, "edge never reads mvp: the outline is not placed on the screen"});
  }
  if (const auto sky = set.find("sky"); sky != set.end()) {
    if (!sky->second.readsType("samplerCube")) {
      rules.push_back({{"SKY"}, "sky reads no samplerCube: the cubemap is never sampled"});
    }
    if (!sky->second.readsUniform("mvp")) {
      rules.push_back({{"SKY"}, "sky never reads mvp: the sky is not placed on the screen"});
    }
  }
  return rules;
}

}  // namespace

bool ProgramReads::readsType(const std::string& type) const {
  return std::any_of(uniforms.begin(), uniforms.end(),
                     [&](const auto& u) { return u.second == type; });
}

ProgramReads parseProgramReads(const std::string& text) {
  ProgramReads reads;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::istringstream words(line);
    std::string kind, name, type, extra;
    words >> kind >> name >> type >> extra;
    if (kind == "uniform" && !name.empty() && !type.empty() && extra.empty()) {
      reads.uniforms[name] = type;
    } else if (kind == "block" && !name.empty() && type.empty()) {
      reads.blocks.insert(name);
    } else if (!kind.empty()) {
      throw std::invalid_argument("program interface, line " + std::to_string(number) + ": '" +
                                  line + "' is neither 'uniform NAME TYPE' nor 'block NAME'");
    }
  }
  return reads;
}

std::vector<MissingInput> missingInputs(const SetInterface& set) {
  const std::vector<Rule> rules = rulesFor(set);
  std::vector<MissingInput> out;
  for (const Criterion& c : criteria()) {
    for (const Rule& rule : rules) {
      if (std::find(rule.criteria.begin(), rule.criteria.end(), c.id) != rule.criteria.end()) {
        out.push_back({c.id, rule.reason});
      }
    }
  }
  return out;
}

void applyMissingInputs(std::vector<CriterionVerdict>& verdicts,
                        const std::vector<MissingInput>& missing) {
  for (CriterionVerdict& v : verdicts) {
    std::string reasons;
    for (const MissingInput& m : missing) {
      if (m.criterion == v.id) reasons += (reasons.empty() ? "" : "; ") + m.reason;
    }
    if (reasons.empty()) continue;
    if (!v.reason.empty()) {
      v.notes.insert(v.notes.begin(), verdictName(v.verdict) + ": " + v.reason);
    }
    if (v.verdict != Verdict::Fail) {
      v.probe.clear();
      v.cause.clear();
    }
    v.verdict = Verdict::Fail;
    v.reason = "not implemented: " + reasons;
  }
}

}  // namespace truelight::grading
