// What a shader set's programs read, and the criteria a set cannot meet whatever its images
// because a program never reads an input the criterion rests on (docs/GRADING.md,
// "Interfaces"). The driver says what a program reads (raster_gl/program_interface.hpp: the
// active uniforms, the blocks a stage references); this module reads that text and holds the
// rules, without a GL context.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "truelight/grading/verdict.hpp"

namespace truelight::grading {

struct ProgramReads {
  std::map<std::string, std::string> uniforms;  // name -> GLSL type
  std::set<std::string> blocks;                 // block names
  bool readsUniform(const std::string& name) const { return uniforms.count(name) != 0; }
  bool readsType(const std::string& type) const;
  bool readsBlock(const std::string& name) const { return blocks.count(name) != 0; }
};

// By program name: "phong", "edge", "sky" (a program the scenes do not draw may be left out).
using SetInterface = std::map<std::string, ProgramReads>;

// raster_gl::interfaceText's lines ("uniform NAME TYPE", "block NAME"); throws
// std::invalid_argument naming a line of another form.
ProgramReads parseProgramReads(const std::string& text);

struct MissingInput {
  std::string criterion;  // "E15"
  std::string reason;     // "phong reads no sampler2D: the diffuse texture is never sampled"
};

// The criteria the set cannot meet, one entry per rule that holds, in criteria() order.
std::vector<MissingInput> missingInputs(const SetInterface& set);

// Every criterion with a missing input fails with "not implemented: REASON" (the reasons of
// several rules joined by "; "), whatever its probes showed: what they said is kept in its
// notes, and a cause they found is kept.
void applyMissingInputs(std::vector<CriterionVerdict>& verdicts,
                        const std::vector<MissingInput>& missing);

}  // namespace truelight::grading
