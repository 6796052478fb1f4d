#include "truelight/grading/submission_report.hpp"

#include <algorithm>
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

std::string statusName(ProbeOutcome::Status s) {
  return s == ProbeOutcome::Status::Pass   ? "pass"
         : s == ProbeOutcome::Status::Fail ? "fail"
                                           : "not run";
}

const Probe* findProbe(const ProbeSet& set, const std::string& name) {
  const auto it = std::find_if(set.probes.begin(), set.probes.end(),
                               [&](const Probe& p) { return p.name == name; });
  return it == set.probes.end() ? nullptr : &*it;
}

std::string image(const std::string& file, const std::string& alt) {
  if (file.empty()) return "";
  return "<a href=\"" + escapeHtml(file) + "\"><img src=\"" + escapeHtml(file) + "\" alt=\"" +
         escapeHtml(alt) + "\" title=\"" + escapeHtml(alt) + "\"></a>";
}

void criteriaTable(std::ostringstream& h, const SubmissionResult& r) {
  h << "<table id=\"criteria\"><tr><th>criterion</th><th>verdict</th><th>why</th>"
       "<th>evidence</th><th>the statement</th></tr>\n";
  for (const CriterionVerdict& v : r.criteria) {
    const Criterion* c = findCriterion(v.id);
    h << "<tr id=\"criterion-" << escapeHtml(v.id) << "\"><td>" << escapeHtml(v.id) << " "
      << escapeHtml(c != nullptr ? c->title : "") << "</td><td class=\"" << cssClass(v.verdict)
      << "\">" << escapeHtml(verdictName(v.verdict)) << "</td><td>" << escapeHtml(v.reason);
    if (!v.cause.empty()) h << "<br>cause found: <b>" << escapeHtml(v.cause) << "</b>";
    for (const std::string& note : v.notes) h << "<br><small>" << escapeHtml(note) << "</small>";
    h << "</td><td>";
    if (!v.probe.empty()) {
      h << "<a href=\"#" << probeAnchor(v.probe) << "\">" << escapeHtml(v.probe) << "</a>";
    }
    h << "</td><td><blockquote lang=\"fr\">" << escapeHtml(c != nullptr ? c->statement : "")
      << "</blockquote></td></tr>\n";
  }
  h << "</table>\n";
}

void probeSection(std::ostringstream& h, const ProbeSet& set, const ProbeOutcome& o) {
  const Probe* p = findProbe(set, o.probe);
  h << "<section class=\"probe\" id=\"" << probeAnchor(o.probe) << "\"><h3>" << escapeHtml(o.probe)
    << ": " << escapeHtml(statusName(o.status)) << "</h3>\n";
  if (p != nullptr) {
    h << "<p>" << escapeHtml(p->isolates) << " Scene " << escapeHtml(p->scene.filename().string())
      << " (" << escapeHtml(p->variant) << (p->camera.empty() ? "" : ", camera " + p->camera)
      << "); judges " << escapeHtml(p->judges.empty() ? "none" : "");
    for (const std::string& id : p->judges) h << escapeHtml(id) << " ";
    h << "; also shows ";
    for (const std::string& id : p->alsoShows) h << escapeHtml(id) << " ";
    h << ".</p>\n";
  }
  if (o.status == ProbeOutcome::Status::NotRun) {
    h << "<p>Cannot run: " << escapeHtml(o.reason) << "</p></section>\n";
    return;
  }
  h << "<p>Stable error " << escapeHtml(errorAgainstThreshold(o)) << "; worst pixel (" << o.worstX
    << ", " << o.worstY << ").";
  if (!o.diagnosis.empty()) h << " Diagnosis: " << escapeHtml(o.diagnosis);
  if (!o.cause.empty()) {
    h << " Cause found: <b>" << escapeHtml(o.cause) << "</b>"
      << (o.causeAlone ? " (the image is the reference rendered with it)" : "") << ".";
  }
  h << "</p>\n<p>Crops around the worst pixel (rasterizer, reference): "
    << image(o.rasterCrop, "rasterizer crop") << image(o.referenceCrop, "reference crop")
    << "</p>\n<p>Whole view (rasterizer, reference, error): " << image(o.rasterPng, "rasterizer")
    << image(o.referencePng, "reference") << image(o.heatPng, "error heat map");
  if (!o.exr.empty()) h << " <a href=\"" << escapeHtml(o.exr) << "\">error layers (EXR)</a>";
  h << "</p></section>\n";
}

json outcomeJson(const ProbeOutcome& o) {
  return {{"probe", o.probe},
          {"status", statusName(o.status)},
          {"reason", o.reason},
          {"stableMax", o.stableMax},
          {"stableMaxError", o.stableMaxError},
          {"unstableFraction", o.unstableFraction},
          {"unstableMaxFraction", o.unstableMaxFraction},
          {"worstPixel", {o.worstX, o.worstY}},
          {"cause", o.cause},
          {"causeAlone", o.causeAlone},
          {"candidates", o.candidates},
          {"residuals", o.residuals},
          {"diagnosis", o.diagnosis},
          {"specularModel", o.specularModel},
          {"files",
           {{"raster", o.rasterPng},
            {"reference", o.referencePng},
            {"heat", o.heatPng},
            {"rasterCrop", o.rasterCrop},
            {"referenceCrop", o.referenceCrop},
            {"exr", o.exr}}}};
}

}  // namespace

std::string probeAnchor(const std::string& probe) {
  return "probe-" + probe;
}

std::string evidenceLink(const SubmissionResult& result, const CriterionVerdict& verdict) {
  return result.name + "/index.html#" +
         (verdict.probe.empty() ? std::string("criterion-") + verdict.id
                                : probeAnchor(verdict.probe));
}

void writeSubmissionReport(const std::filesystem::path& dir, const ProbeSet& set,
                           const SubmissionResult& r) {
  std::ostringstream h;
  h << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>truelight grade: "
    << escapeHtml(r.name) << "</title><style>" << detail::gradingStyle()
    << "</style></head><body>\n<h1>" << escapeHtml(r.name) << "</h1>\n<p id=\"source\">From "
    << escapeHtml(r.source);
  if (r.graded) {
    h << "; shaders found in " << escapeHtml(r.folder.empty() ? "its top folder" : r.folder);
    if (!r.note.empty()) h << " (" << escapeHtml(r.note) << ")";
    h << ". Specular model: "
      << escapeHtml(r.specularModel.empty() ? "undetermined" : r.specularModel) << ".";
  }
  h << " <a href=\"../index.html\">Class summary</a>.</p>\n";
  if (!r.graded) {
    h << "<p id=\"problem\" class=\"not-graded\">Not graded: " << escapeHtml(r.problem) << "</p>\n";
  } else if (!r.problem.empty()) {
    h << "<pre id=\"problem\" class=\"fail\">" << escapeHtml(r.problem) << "</pre>\n";
  }
  if (!r.criteria.empty()) criteriaTable(h, r);
  for (const ProbeOutcome& o : r.probes) probeSection(h, set, o);
  h << "</body></html>\n";
  detail::writeFileAtomically(dir / "index.html", h.str());

  json j = {{"schema", kGradeSchema}, {"name", r.name},
            {"source", r.source},     {"graded", r.graded},
            {"problem", r.problem},   {"folder", r.folder},
            {"note", r.note},         {"specularModel", r.specularModel},
            {"seconds", r.seconds}};
  j["criteria"] = json::array();
  for (const CriterionVerdict& v : r.criteria) {
    j["criteria"].push_back({{"id", v.id},
                             {"verdict", verdictName(v.verdict)},
                             {"reason", v.reason},
                             {"probe", v.probe},
                             {"cause", v.cause},
                             {"notes", v.notes}});
  }
  j["probes"] = json::array();
  for (const ProbeOutcome& o : r.probes) j["probes"].push_back(outcomeJson(o));
  detail::writeFileAtomically(dir / "grade.json", j.dump(2) + "\n");
}

}  // namespace truelight::grading
