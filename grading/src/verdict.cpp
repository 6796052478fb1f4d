#include "truelight/grading/verdict.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "truelight/grading/criteria.hpp"

namespace truelight::grading {

namespace {

std::string sci(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2e", v);
  return buffer;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string joinedIds(const std::vector<std::string>& ids) {
  std::string s;
  for (const std::string& id : ids) s += (s.empty() ? "" : ", ") + id;
  return s.empty() ? "no criterion" : s;
}

// One probe's reading of one criterion.
struct Reading {
  Verdict verdict;
  std::string reason;
  bool primary = false;  // the probe judges the criterion (rather than only showing it)
  bool named = false;    // a cause is blamed
  double badness = 0.0;  // how far over its thresholds (to choose the evidence of a fail)
};

double badnessOf(const ProbeOutcome& o) {
  return std::max(o.stableMax / std::max(o.stableMaxError, 1e-30),
                  o.unstableFraction / std::max(o.unstableMaxFraction, 1e-30));
}

// The cause a probe's failure is blamed on: the diagnosis's, where the image is exactly the
// reference rendered with it, or where the probe shows a criterion it breaks. An approximate
// explanation that points at criteria the probe was not built to show (the outline heuristic
// on a spot's ambient light) is weak evidence: the failure counts as unexplained.
std::string blamedCause(const Probe& probe, const ProbeOutcome& o) {
  if (o.status != ProbeOutcome::Status::Fail || o.cause.empty() || o.causeAlone) return o.cause;
  for (const std::string& id : criteriaBrokenBy(o.cause)) {
    if (probe.shows(id)) return o.cause;
  }
  return "";
}

// The criteria failed through a named cause anywhere: what an unexplained failure must not be
// blamed on twice.
std::set<std::string> failedThroughCauses(const ProbeSet& set,
                                          const std::vector<ProbeOutcome>& outcomes) {
  std::set<std::string> out;
  for (const ProbeOutcome& o : outcomes) {
    const auto probe = std::find_if(set.probes.begin(), set.probes.end(),
                                    [&](const Probe& p) { return p.name == o.probe; });
    if (probe == set.probes.end() || o.status != ProbeOutcome::Status::Fail) continue;
    for (const std::string& id : criteriaBrokenBy(blamedCause(*probe, o))) out.insert(id);
  }
  return out;
}

bool readingOf(const Probe& probe, const ProbeOutcome& o, const std::string& id,
               const std::set<std::string>& causeFails, Reading& r) {
  const std::string cause = blamedCause(probe, o);
  const std::vector<std::string> broken = criteriaBrokenBy(cause);
  if (!probe.shows(id) && !contains(broken, id)) return false;
  r.primary = contains(probe.judges, id);
  r.badness = badnessOf(o);
  const std::string error = errorAgainstThreshold(o);
  switch (o.status) {
    case ProbeOutcome::Status::NotRun:
      r = {Verdict::CannotJudge, probe.name + " cannot run: " + o.reason, r.primary, false, 0.0};
      return true;
    case ProbeOutcome::Status::Pass:
      r.verdict = Verdict::Pass;
      r.reason = probe.name + " passes (stable error " + error + ")";
      return true;
    case ProbeOutcome::Status::Fail:
      break;
  }
  r.named = !cause.empty();
  if (!cause.empty()) {
    if (contains(broken, id)) {
      r.verdict = Verdict::Fail;
      r.reason = probe.name + " fails (stable error " + error + "): " + cause + ", which breaks " +
                 joinedIds(broken);
    } else if (o.causeAlone) {
      r.verdict = Verdict::Pass;
      r.reason = probe.name + " is the reference rendered with " + cause + " (which breaks " +
                 joinedIds(broken) + "): apart from that, right";
    } else {
      r.verdict = Verdict::CannotJudge;
      r.reason = probe.name + " fails because of " + cause + " (" + joinedIds(broken) +
                 "), which hides " + id;
    }
    return true;
  }
  if (r.primary) {
    std::string blurred;
    for (const std::string& other : causeFails) {
      if (other != id && probe.shows(other)) blurred += (blurred.empty() ? "" : ", ") + other;
    }
    if (!blurred.empty()) {
      r.verdict = Verdict::CannotJudge;
      r.reason = probe.name + " fails without a known cause, and it also shows " + blurred +
                 ", which fails elsewhere: it cannot tell " + id + " apart";
    } else {
      r.verdict = Verdict::Fail;
      r.reason =
          probe.name + " fails (stable error " + error + ") and no known mistake explains it";
    }
    return true;
  }
  r.verdict = Verdict::CannotJudge;
  r.reason = probe.name + " fails without a known cause (it only shows " + id + ")";
  return true;
}

}  // namespace

std::string verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Pass:
      return "pass";
    case Verdict::Fail:
      return "fail";
    case Verdict::CannotJudge:
      break;
  }
  return "cannot judge";
}

Verdict parseVerdict(const std::string& name) {
  if (name == "pass") return Verdict::Pass;
  if (name == "fail") return Verdict::Fail;
  if (name == "cannot judge") return Verdict::CannotJudge;
  throw std::invalid_argument("unknown verdict '" + name + "'");
}

std::string errorAgainstThreshold(const ProbeOutcome& o) {
  return sci(o.stableMax) + " against " + sci(o.stableMaxError) + ", unstable pixels over " +
         "tolerance " + sci(o.unstableFraction) + " against " + sci(o.unstableMaxFraction);
}

std::vector<CriterionVerdict> judgeCriteria(const ProbeSet& set,
                                            const std::vector<ProbeOutcome>& outcomes) {
  const std::set<std::string> causeFails = failedThroughCauses(set, outcomes);
  std::vector<CriterionVerdict> out;
  for (const Criterion& c : criteria()) {
    CriterionVerdict v;
    v.id = c.id;
    std::vector<std::pair<const ProbeOutcome*, Reading>> readings;
    for (const ProbeOutcome& o : outcomes) {
      const auto probe = std::find_if(set.probes.begin(), set.probes.end(),
                                      [&](const Probe& p) { return p.name == o.probe; });
      if (probe == set.probes.end()) continue;
      Reading r{Verdict::CannotJudge, "", false, false, 0.0};
      if (readingOf(*probe, o, v.id, causeFails, r)) readings.emplace_back(&o, r);
    }
    const auto pick = [&](Verdict wanted) -> const std::pair<const ProbeOutcome*, Reading>* {
      const std::pair<const ProbeOutcome*, Reading>* best = nullptr;
      for (const auto& entry : readings) {
        if (entry.second.verdict != wanted) continue;
        // A fail: the worst, a cause named first; a pass: a probe that judges C first.
        const auto key = [&](const auto& e) {
          return std::make_tuple(e.second.named, e.second.primary, e.second.badness);
        };
        if (best == nullptr ||
            (wanted == Verdict::Fail ? key(entry) > key(*best)
                                     : entry.second.primary && !best->second.primary)) {
          best = &entry;
        }
      }
      return best;
    };
    const auto* decided = pick(Verdict::Fail);
    if (decided == nullptr) decided = pick(Verdict::Pass);
    if (decided == nullptr) decided = pick(Verdict::CannotJudge);
    if (decided == nullptr) {
      v.verdict = Verdict::CannotJudge;
      v.reason = "no probe of this set shows it";
    } else {
      v.verdict = decided->second.verdict;
      v.reason = decided->second.reason;
      v.probe = decided->first->probe;
      if (v.verdict == Verdict::Fail) {
        const auto probe = std::find_if(set.probes.begin(), set.probes.end(),
                                        [&](const Probe& p) { return p.name == v.probe; });
        v.cause = blamedCause(*probe, *decided->first);
      }
      for (const auto& entry : readings) {
        if (&entry != decided && entry.second.verdict != Verdict::Pass) {
          v.notes.push_back(verdictName(entry.second.verdict) + ": " + entry.second.reason);
        }
      }
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<CriterionVerdict> failAll(const std::string& reason) {
  std::vector<CriterionVerdict> out;
  for (const Criterion& c : criteria()) {
    CriterionVerdict v;
    v.id = c.id;
    v.verdict = Verdict::Fail;
    v.reason = reason;
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace truelight::grading
