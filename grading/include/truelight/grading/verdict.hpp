// From what each probe showed to a verdict per criterion: pass, fail or cannot judge, with the
// reason and the probe that decided it (docs/GRADING.md, "Verdicts").
//
// A probe's outcome counts for criterion C when the probe judges or shows C, or when its
// diagnosis names a cause that breaks C:
//  - the probe did not run (the shaders cannot hold the scene): cannot judge, with the reason;
//  - it passes: pass;
//  - it fails and the blamed cause breaks C: fail; where the probe's image ties between causes
//    (the same residual: a spot's light gone, whichever way), fail only if all of them break C,
//    else cannot judge;
//  - it fails for a cause that breaks other criteria: pass where the probe's image is exactly
//    the reference rendered with that cause (the rest is right), otherwise cannot judge (the
//    cause hides C);
//  - it fails and nothing explains it: fail for the criteria it judges, unless another
//    criterion it shows fails through a named cause (then cannot judge: the probe cannot tell
//    them apart), and cannot judge for those it only shows.
// The blamed cause: the diagnosis's when it renders the probe's image exactly; otherwise a cause
// that renders another probe's image exactly, where this probe's ranking holds it (one mistake
// explaining everything before another one explaining this probe approximately); otherwise the
// diagnosis's where it breaks a criterion the probe shows; otherwise none (unexplained).
// C fails when one outcome fails it; else passes when one passes it; else cannot be judged.
#pragma once

#include <string>
#include <vector>

#include "truelight/grading/probe_set.hpp"

namespace truelight::grading {

enum class Verdict { Pass, Fail, CannotJudge };

std::string verdictName(Verdict verdict);  // "pass", "fail", "cannot judge"
// Throws std::invalid_argument for another name.
Verdict parseVerdict(const std::string& name);

struct ProbeOutcome {
  enum class Status { Pass, Fail, NotRun };
  std::string probe;
  Status status = Status::NotRun;
  std::string reason;                            // NotRun: why it could not run
  double stableMax = 0.0, stableMaxError = 0.0;  // the worst stable pixel's error, the threshold
  double unstableFraction = 0.0, unstableMaxFraction = 0.0;
  int worstX = -1, worstY = -1;
  std::string cause;        // the diagnosis's best candidate, where it explains the failure
  bool causeAlone = false;  // the image passes against the reference rendered with the cause
  // The diagnosis's ranking, best first (at most 8), and each candidate's residual.
  std::vector<std::string> candidates;
  std::vector<double> residuals;
  std::string diagnosis;  // the diagnosis's sentence
  std::string specularModel;
  // Evidence, relative to the submission's report folder ("" : none).
  std::string rasterPng, referencePng, heatPng, rasterCrop, referenceCrop, exr;
};

struct CriterionVerdict {
  std::string id;
  Verdict verdict = Verdict::CannotJudge;
  std::string reason;              // one sentence
  std::string probe;               // the probe whose outcome decided it ("" : none)
  std::string cause;               // the cause found, for a fail explained by the diagnosis
  std::vector<std::string> notes;  // other probes' outcomes that did not decide it
};

// One verdict per criterion of criteria(), in its order.
std::vector<CriterionVerdict> judgeCriteria(const ProbeSet& set,
                                            const std::vector<ProbeOutcome>& outcomes);

// The specular model a set uses: a vote of the probes that failed against the Phong reference
// (passed against Blinn's, or diagnosed Phong or Blinn); with no such probe, "Phong" where one
// passed against the Phong reference, else "undetermined".
std::string specularReading(const std::vector<ProbeOutcome>& outcomes);

// Every criterion failed for one reason (a set that does not compile).
std::vector<CriterionVerdict> failAll(const std::string& reason);

// "1.2e-05 against 1e-03": a probe's error against its threshold, for sentences.
std::string errorAgainstThreshold(const ProbeOutcome& outcome);

}  // namespace truelight::grading
