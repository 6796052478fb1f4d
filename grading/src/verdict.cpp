#include "truelight/grading/verdict.hpp"

#include <algorithm>
#include <cmath>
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

// What a probe's failure is blamed on (verdict.hpp): one cause, or several that tie.
struct Blame {
  std::vector<std::string> causes;  // empty: unexplained
  bool exact = false;               // the image is the reference rendered with the cause
};

// The candidates whose residual equals the best one's.
std::vector<std::string> tiedWithBest(const ProbeOutcome& o) {
  std::vector<std::string> out = {o.cause};
  if (o.candidates.empty() || o.candidates.front() != o.cause) return out;
  const double best = o.residuals.front();
  for (std::size_t i = 1; i < o.candidates.size() && i < o.residuals.size(); ++i) {
    if (std::abs(o.residuals[i] - best) <= 1e-12 + 1e-6 * best) out.push_back(o.candidates[i]);
  }
  return out;
}

// Causes that render some probe's image exactly, and alone.
std::set<std::string> exactCauses(const std::vector<ProbeOutcome>& outcomes) {
  std::set<std::string> out;
  for (const ProbeOutcome& o : outcomes) {
    if (o.status == ProbeOutcome::Status::Fail && o.causeAlone && tiedWithBest(o).size() == 1) {
      out.insert(o.cause);
    }
  }
  return out;
}

Blame blameOf(const Probe& probe, const ProbeOutcome& o, const std::set<std::string>& exact) {
  if (o.status != ProbeOutcome::Status::Fail || o.cause.empty()) return {};
  const std::vector<std::string> tied = tiedWithBest(o);
  if (o.causeAlone) return {tied, true};
  for (const std::string& c : o.candidates) {
    if (exact.count(c) != 0) return {{c}, false};
  }
  for (const std::string& c : tied) {
    for (const std::string& id : criteriaBrokenBy(c)) {
      if (probe.shows(id)) return {tied, false};
    }
  }
  return {};
}

std::string causesText(const Blame& b) {
  std::string s;
  for (const std::string& c : b.causes) s += (s.empty() ? "" : " or ") + c;
  return s;
}

// The criteria every cause of a blame breaks.
std::vector<std::string> brokenByAll(const Blame& b) {
  if (b.causes.empty()) return {};
  std::vector<std::string> out = criteriaBrokenBy(b.causes.front());
  for (std::size_t i = 1; i < b.causes.size(); ++i) {
    const std::vector<std::string> other = criteriaBrokenBy(b.causes[i]);
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](const std::string& id) { return !contains(other, id); }),
              out.end());
  }
  return out;
}

bool brokenByAny(const Blame& b, const std::string& id) {
  return std::any_of(b.causes.begin(), b.causes.end(),
                     [&](const std::string& c) { return contains(criteriaBrokenBy(c), id); });
}

const Probe* findProbe(const ProbeSet& set, const std::string& name) {
  const auto it = std::find_if(set.probes.begin(), set.probes.end(),
                               [&](const Probe& p) { return p.name == name; });
  return it == set.probes.end() ? nullptr : &*it;
}

bool readingOf(const Probe& probe, const ProbeOutcome& o, const Blame& blame, const std::string& id,
               const std::set<std::string>& causeFails, Reading& r) {
  if (!probe.shows(id) && !brokenByAny(blame, id)) return false;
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
  r.named = !blame.causes.empty();
  if (r.named) {
    const std::string causes = causesText(blame);
    const std::vector<std::string> all = brokenByAll(blame);
    if (contains(all, id)) {
      r.verdict = Verdict::Fail;
      r.reason = probe.name + " fails (stable error " + error + "): " + causes + ", which breaks " +
                 joinedIds(all);
    } else if (brokenByAny(blame, id)) {
      r.verdict = Verdict::CannotJudge;
      r.reason = probe.name + " fails in a way " + causes + " explain alike, which " + id +
                 " does not decide";
    } else if (blame.exact) {
      r.verdict = Verdict::Pass;
      r.reason =
          probe.name + " is the reference rendered with " + causes + ": apart from that, right";
    } else {
      r.verdict = Verdict::CannotJudge;
      r.reason = probe.name + " fails because of " + causes + ", which hides " + id;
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
  const std::set<std::string> exact = exactCauses(outcomes);
  std::vector<std::pair<const Probe*, Blame>> blames;
  std::set<std::string> causeFails;  // what an unexplained failure must not be blamed on twice
  for (const ProbeOutcome& o : outcomes) {
    const Probe* probe = findProbe(set, o.probe);
    blames.emplace_back(probe, probe != nullptr ? blameOf(*probe, o, exact) : Blame{});
    for (const std::string& id : brokenByAll(blames.back().second)) causeFails.insert(id);
  }
  std::vector<CriterionVerdict> out;
  for (const Criterion& c : criteria()) {
    CriterionVerdict v;
    v.id = c.id;
    struct Entry {
      const ProbeOutcome* outcome;
      const Blame* blame;
      Reading reading;
    };
    std::vector<Entry> readings;
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      if (blames[i].first == nullptr) continue;
      Reading r{Verdict::CannotJudge, "", false, false, 0.0};
      if (readingOf(*blames[i].first, outcomes[i], blames[i].second, v.id, causeFails, r)) {
        readings.push_back({&outcomes[i], &blames[i].second, r});
      }
    }
    const auto pick = [&](Verdict wanted) -> const Entry* {
      const Entry* best = nullptr;
      for (const Entry& e : readings) {
        if (e.reading.verdict != wanted) continue;
        // A fail: a cause named first, then the worst; a pass: a probe that judges C first.
        const auto key = [](const Entry& x) {
          return std::make_tuple(x.reading.named, x.reading.primary, x.reading.badness);
        };
        if (best == nullptr ||
            (wanted == Verdict::Fail ? key(e) > key(*best)
                                     : e.reading.primary && !best->reading.primary)) {
          best = &e;
        }
      }
      return best;
    };
    const Entry* decided = pick(Verdict::Fail);
    if (decided == nullptr) decided = pick(Verdict::Pass);
    if (decided == nullptr) decided = pick(Verdict::CannotJudge);
    if (decided == nullptr) {
      v.verdict = Verdict::CannotJudge;
      v.reason = "no probe of this set shows it";
    } else {
      v.verdict = decided->reading.verdict;
      v.reason = decided->reading.reason;
      v.probe = decided->outcome->probe;
      if (v.verdict == Verdict::Fail) v.cause = causesText(*decided->blame);
      for (const Entry& e : readings) {
        if (&e != decided && e.reading.verdict != Verdict::Pass) {
          v.notes.push_back(verdictName(e.reading.verdict) + ": " + e.reading.reason);
        }
      }
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::string specularReading(const std::vector<ProbeOutcome>& outcomes) {
  int blinn = 0, phong = 0;
  bool passed = false;
  for (const ProbeOutcome& o : outcomes) {
    blinn += o.specularModel == "Blinn";
    phong += o.specularModel == "Phong";
    passed = passed || (o.status == ProbeOutcome::Status::Pass && o.specularModel.empty());
  }
  if (blinn + phong == 0) return passed ? "Phong" : "undetermined";
  return blinn > phong ? "Blinn" : phong > blinn ? "Phong" : "undetermined";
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
