#include "truelight/reports/report.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <future>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "truelight/files/atomic_file.hpp"
#include "truelight/files/safe_names.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/images/layered_image.hpp"
#include "truelight/reports/junit.hpp"

namespace truelight::reports {

namespace fs = std::filesystem;

namespace {

void writeTextFile(const fs::path& file, const std::string& text) {
  try {
    files::writeFileAtomically(file, text);
  } catch (const files::FileWriteError& e) {
    throw images::ImageIoError(e.what());
  }
}

// A margin (or PSNR) where it is a number; null where nothing was measured against it (no error,
// no pixel): a report says so rather than print a stand-in number.
nlohmann::json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// JSON has no infinity: a huge finite stand-in keeps every figure a number.
double finite(double v) {
  return std::isfinite(v) ? v : 1e30;
}

nlohmann::json toJson(const ErrorStats& s) {
  return {{"pixels", s.pixels},
          {"mean", finite(s.mean)},
          {"rms", finite(s.rms)},
          {"max", finite(s.max)},
          {"maxPixel", {s.maxX, s.maxY}},
          {"maxRaster", {finite(s.maxRaster[0]), finite(s.maxRaster[1]), finite(s.maxRaster[2])}},
          {"maxReference", {s.maxReference[0], s.maxReference[1], s.maxReference[2]}},
          {"psnr", s.pixels > 0 && s.rms > 0.0 ? nlohmann::json(s.psnr) : nlohmann::json(nullptr)},
          {"fractionOver", s.fractionOver}};
}

nlohmann::json toJson(const Diagnosis& d) {
  nlohmann::json j{{"ran", d.ran},
                   {"explained", d.explained},
                   {"baseResidual", d.baseResidual},
                   {"specularModel", d.specularModel},
                   {"reading", d.reading},
                   {"summary", d.summary}};
  j["ranked"] = nlohmann::json::array();
  for (const Candidate& c : d.ranked) {
    j["ranked"].push_back({{"name", c.name}, {"criterion", c.criterion}, {"residual", c.residual}});
  }
  j["worstPixels"] = nlohmann::json::array();
  for (const auto& p : d.worstPixels) j["worstPixels"].push_back({p[0], p[1]});
  return j;
}

nlohmann::json toJson(const Provenance& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : p.entries) j[name] = value;
  return j;
}

std::string objectName(const ViewResult& v, int id) {
  if (id < 0) return "sky";
  if (id < static_cast<int>(v.objectNames.size())) return v.objectNames[id];
  return "object " + std::to_string(id);
}

nlohmann::json toJson(const ViewResult& v) {
  const ViewComparison& c = v.comparison;
  nlohmann::json j{{"scene", v.scene},
                   {"variant", v.variant},
                   {"camera", v.camera},
                   {"name", v.name},
                   {"width", c.width},
                   {"height", c.height},
                   {"pass", c.pass},
                   {"error", v.error},
                   {"errorType", v.error.empty() ? std::string() : v.errorType},
                   {"errorFile", v.errorFile},
                   {"errorLog", v.errorLog},
                   {"seconds", v.seconds},
                   {"stable", toJson(c.stable)},
                   {"unstable", toJson(c.unstable)},
                   {"stableMargin", numberOrNull(c.stableMargin)},
                   {"unstableMargin", numberOrNull(c.unstableMargin)},
                   {"lodRangePixels", c.lodRange},
                   {"edgeUnstablePixels", c.edgeUnstable},
                   {"diagnosis", toJson(v.diagnosis)},
                   {"provenance", toJson(v.provenance)},
                   {"files",
                    {{"exr", v.exrFile},
                     {"raster", v.rasterPng},
                     {"reference", v.referencePng},
                     {"heat", v.heatPng}}}};
  j["aux"] = {{"present", c.aux.present},
              {"meanNormalAngleDeg", c.aux.meanNormalAngleDeg},
              {"maxNormalAngleDeg", c.aux.maxNormalAngleDeg},
              {"meanPositionError", c.aux.meanPositionError},
              {"maxPositionError", c.aux.maxPositionError},
              {"meanUvError", c.aux.meanUvError},
              {"maxUvError", c.aux.maxUvError},
              {"objectMismatches", c.aux.objectMismatches}};
  j["objects"] = nlohmann::json::array();
  for (const ObjectStats& o : c.objects) {
    j["objects"].push_back({{"id", o.id},
                            {"name", objectName(v, o.id)},
                            {"stable", toJson(o.stable)},
                            {"unstable", toJson(o.unstable)}});
  }
  return j;
}

std::string escape(const std::string& text) {
  return files::escapeMarkup(text);
}

std::string sci(double v) {
  std::ostringstream s;
  s << std::setprecision(3) << std::scientific << finite(v);
  return s.str();
}

// An object's row for its stable or unstable pixels ("stable", "unstable"): where it has none, one
// cell says so (a PSNR of 0 would read as the worst score); an exact match has no PSNR either.
void statsCells(std::ostringstream& h, const ErrorStats& s, const char* kind) {
  h << "<td>" << s.pixels << "</td>";
  if (s.pixels == 0) {
    h << "<td colspan=\"5\" class=\"none\">no " << kind << " pixels</td>";
    return;
  }
  h << "<td>" << sci(s.mean) << "</td><td>" << sci(s.rms) << "</td><td>" << sci(s.max);
  if (s.maxX >= 0) h << " @(" << s.maxX << "," << s.maxY << ")";
  h << "</td><td>";
  if (s.rms > 0.0) {
    h << std::fixed << std::setprecision(1) << s.psnr << std::defaultfloat;
  } else {
    h << "exact";
  }
  h << "</td><td>" << sci(s.fractionOver) << "</td>";
}

// The sweep's charts, speed-accuracy first, each linked to its SVG with its sentence.
void sweepSection(std::ostringstream& h, const SweepSection& sweep) {
  h << "<section class=\"sweep\" id=\"sweep\">\n<h2>Speed and accuracy / Stability</h2>\n<p>"
    << escape(sweep.summary) << ". Raw data: <a href=\"" << escape(sweep.results) << "\">"
    << escape(sweep.results) << "</a>; click a chart for its SVG.</p>\n";
  for (const auto& [kind, heading] :
       {std::pair<std::string, std::string>{"speed-accuracy", "Speed and accuracy"},
        {"stability", "Stability"}}) {
    bool any = false;
    for (const SweepChart& c : sweep.charts) {
      if (c.kind != kind) continue;
      if (!any) h << "<h3>" << heading << "</h3>\n";
      any = true;
      h << "<figure class=\"chart\" id=\"chart-" << escape(c.name) << "\"><a href=\""
        << escape(c.svg) << "\"><img class=\"chart\" src=\"" << escape(c.png) << "\" alt=\""
        << escape(c.title) << "\"></a><figcaption><b>" << escape(c.title) << ".</b> "
        << escape(c.sentence) << "</figcaption></figure>\n";
    }
  }
  h << "</section>\n";
}

// What the run was made from, under the summary: one row a key.
void provenanceTable(std::ostringstream& h, const Provenance& p) {
  h << "<details id=\"provenance\"><summary>Made from</summary>\n<table class=\"provenance\">\n";
  for (const auto& [name, value] : p.entries) {
    h << "<tr><th>" << escape(name) << "</th><td><code>" << escape(value) << "</code></td></tr>\n";
  }
  h << "</table></details>\n";
}

// The view's own provenance (its scene file and hash, the GL strings), one line.
void viewProvenance(std::ostringstream& h, const ViewResult& v) {
  if (v.provenance.entries.empty()) return;
  h << "<p class=\"provenance\">";
  const char* separator = "";
  for (const auto& [name, value] : v.provenance.entries) {
    h << separator << escape(name) << " <code>" << escape(value) << "</code>";
    separator = "; ";
  }
  h << "</p>\n";
}

// A view that could not run: what stopped it, the file at fault and what the compiler or the
// driver said, in place of the images and statistics it does not have.
void errorSection(std::ostringstream& h, const ViewResult& v) {
  h << "<section class=\"view error\" id=\"" << escape(v.name) << "\">\n<h2 class=\"fail\">ERROR "
    << escape(v.scene) << " / " << escape(v.variant) << " / " << escape(v.camera) << "</h2>\n"
    << "<p class=\"error\">could not run (" << escape(v.errorType) << "): " << escape(v.error)
    << "</p>\n";
  if (!v.errorFile.empty()) {
    h << "<p class=\"error-file\">file: <code>" << escape(v.errorFile) << "</code></p>\n";
  }
  if (!v.errorLog.empty()) h << "<pre class=\"error-log\">" << escape(v.errorLog) << "</pre>\n";
  viewProvenance(h, v);
  h << "</section>\n";
}

// The first view that could not run, as report.json's top-level "error" (null where none).
nlohmann::json runError(const std::vector<ViewResult>& views) {
  for (const ViewResult& v : views) {
    if (v.error.empty()) continue;
    return {{"view", v.name},
            {"type", v.errorType},
            {"message", v.error},
            {"file", v.errorFile},
            {"log", v.errorLog}};
  }
  return nullptr;
}

// The views as a report lists them: those that could not run, then those that fail, then those
// that pass, each group in the suite's order.
std::vector<const ViewResult*> triageOrder(const std::vector<ViewResult>& views) {
  std::vector<const ViewResult*> order;
  for (int group = 0; group < 3; ++group) {
    for (const ViewResult& v : views) {
      const int g = !v.error.empty() ? 0 : !v.comparison.pass ? 1 : 2;
      if (g == group) order.push_back(&v);
    }
  }
  return order;
}

// What went wrong in a view, in one line: the error, or the diagnosis' first sentence, or the
// figure over its limit.
std::string causeLine(const ViewResult& v, const Thresholds& t) {
  if (!v.error.empty()) return "could not run (" + v.errorType + "): " + v.error;
  const ViewComparison& c = v.comparison;
  if (c.pass) return "passes";
  const std::string& d = v.diagnosis.summary;
  if (v.diagnosis.ran && !d.empty())
    return d.substr(0, d.find(". ") == std::string::npos ? d.size() : d.find(". ") + 1);
  return c.stable.max > t.stableMaxError
             ? "stable max " + againstLimit(c.stable.max, t.stableMaxError)
             : "unstable over tolerance " +
                   againstLimit(c.unstable.fractionOver, t.unstableMaxFraction);
}

// The summary at the top: every view that fails or could not run, first, each a link to its
// section with its cause; the passing ones folded after them.
void triageList(std::ostringstream& h, const std::vector<const ViewResult*>& order,
                const Thresholds& t) {
  h << "<nav id=\"triage\"><ol class=\"failing\">\n";
  std::size_t passing = 0;
  for (const ViewResult* v : order) {
    if (v->error.empty() && v->comparison.pass) {
      ++passing;
      continue;
    }
    h << "<li class=\"fail\"><a href=\"#" << escape(v->name) << "\">"
      << (v->error.empty() ? "FAIL " : "ERROR ") << escape(v->scene) << " / " << escape(v->variant)
      << " / " << escape(v->camera) << "</a>: " << escape(causeLine(*v, t)) << "</li>\n";
  }
  h << "</ol>\n";
  if (passing > 0) {
    h << "<details class=\"passing\"><summary>" << passing << " passing</summary><ul>\n";
    for (const ViewResult* v : order) {
      if (!v->error.empty() || !v->comparison.pass) continue;
      h << "<li class=\"pass\"><a href=\"#" << escape(v->name) << "\">PASS " << escape(v->scene)
        << " / " << escape(v->variant) << " / " << escape(v->camera) << "</a></li>\n";
    }
    h << "</ul></details>\n";
  }
  h << "</nav>\n";
}

std::string html(const std::vector<ViewResult>& views, const Thresholds& t,
                 const std::string& title, const SweepSection& sweep, const Provenance& run) {
  int failures = 0, errors = 0;
  for (const ViewResult& v : views) {
    failures += v.comparison.pass ? 0 : 1;
    errors += v.error.empty() ? 0 : 1;
  }
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" << escape(title)
    << "</title>\n<style>\n"
    << "body{font-family:sans-serif;margin:16px;background:#fafafa;color:#222}\n"
    << "section{background:#fff;border:1px solid #ccc;margin:12px 0;padding:8px 12px}\n"
    << ".pass{color:#070}.fail{color:#b00}\n"
    << ".images{display:flex;gap:8px}.images figure{margin:0;flex:1 1 0;min-width:0}\n"
    << ".swap{position:relative}.swap img.ref{position:absolute;left:0;top:0;opacity:0}\n"
    << ".swap:hover img.ref{opacity:1}\nimg{width:100%;display:block;image-rendering:pixelated}\n"
    << "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:2px "
       "6px}\n"
    << "figure.chart{margin:12px 0}img.chart{max-width:1100px;image-rendering:auto}\n"
    << "</style></head><body>\n<h1>" << escape(title) << "</h1>\n<p id=\"summary\">"
    << views.size() - failures << " of " << views.size() << " views pass; thresholds: stable max "
    << sci(t.stableMaxError) << ", unstable tolerance " << sci(t.unstableTolerance)
    << " on at most " << sci(t.unstableMaxFraction) << " of the unstable pixels."
    << (errors == 0 ? std::string()
                    : " " + std::to_string(errors) + " could not run: " +
                          escape(runError(views)["message"].get<std::string>()) + ".")
    << (sweep.charts.empty() ? ""
                             : " <a href=\"#sweep\">Speed and accuracy / Stability charts</a>.")
    << "</p>\n";
  provenanceTable(h, run);
  const std::vector<const ViewResult*> order = triageOrder(views);
  triageList(h, order, t);
  bool folded = false;
  for (const ViewResult* view : order) {
    const ViewResult& v = *view;
    if (!v.error.empty()) {
      errorSection(h, v);
      continue;
    }
    const ViewComparison& c = v.comparison;
    if (c.pass && !folded) {
      // The passing views after the failures, folded: a failure is never under them.
      h << "<details id=\"passing\"><summary>" << views.size() - failures
        << " passing views</summary>\n";
      folded = true;
    }
    h << "<section class=\"view\" id=\"" << escape(v.name) << "\">\n<h2 class=\""
      << (c.pass ? "pass" : "fail") << "\">" << (c.pass ? "PASS " : "FAIL ") << escape(v.scene)
      << " / " << escape(v.variant) << " / " << escape(v.camera) << "</h2>\n"
      << "<div class=\"images\">\n<figure><div class=\"swap\"><img class=\"raster\" src=\""
      << escape(v.rasterPng) << "\" alt=\"raster\"><img class=\"ref\" src=\""
      << escape(v.referencePng) << "\" alt=\"reference\"></div><figcaption>raster (hover: "
      << "reference)</figcaption></figure>\n<figure><div class=\"swap\"><img class=\"raster\" "
         "src=\""
      << escape(v.referencePng) << "\" alt=\"reference\"><img class=\"ref\" src=\""
      << escape(v.rasterPng) << "\" alt=\"raster\"></div><figcaption>reference (hover: raster)"
      << "</figcaption></figure>\n<figure><div class=\"swap\"><img class=\"heat\" src=\""
      << escape(v.heatPng) << "\" alt=\"heat map\"><img class=\"ref\" src=\"" << escape(v.rasterPng)
      << "\" alt=\"raster\"></div><figcaption>error heat map, log 1e-6 (blue) to 1 (red) (hover: "
      << "raster)</figcaption></figure>\n</div>\n"
      << "<p class=\"figures\">stable pixels: max "
      << escape(againstLimit(c.stable.max, t.stableMaxError))
      << "; unstable pixels over tolerance: "
      << escape(againstLimit(c.unstable.fractionOver, t.unstableMaxFraction))
      << ". Error layers: <a href=\"" << escape(v.exrFile) << "\">" << escape(v.exrFile)
      << "</a></p>\n";
    viewProvenance(h, v);
    if (c.aux.present) {
      h << "<p>auxiliary layers: normal angle max " << sci(c.aux.maxNormalAngleDeg)
        << " deg, position max " << sci(c.aux.maxPositionError) << ", uv max "
        << sci(c.aux.maxUvError) << ", object-id mismatches " << c.aux.objectMismatches << "</p>\n";
    }
    h << "<p class=\"diagnosis\">diagnosis: "
      << escape(!v.diagnosis.summary.empty() ? v.diagnosis.summary
                                             : std::string("not needed (the view passes)"))
      << "</p>\n";
    if (v.diagnosis.ran && !v.diagnosis.ranked.empty()) {
      h << "<table "
           "class=\"candidates\"><tr><th>candidate</th><th>criterion</th><th>residual</th></tr>\n";
      for (std::size_t i = 0; i < v.diagnosis.ranked.size() && i < 6; ++i) {
        const Candidate& k = v.diagnosis.ranked[i];
        h << "<tr><td>" << escape(k.name) << "</td><td>" << escape(k.criterion) << "</td><td>"
          << sci(k.residual) << "</td></tr>\n";
      }
      h << "</table>\n";
    }
    h << "<table class=\"objects\"><tr><th rowspan=\"2\">object</th><th colspan=\"6\">stable</th>"
      << "<th colspan=\"6\">unstable</th></tr><tr>";
    for (int k = 0; k < 2; ++k)
      h << "<th>pixels</th><th>mean</th><th>RMS</th><th>max</th><th>PSNR</th><th>over</th>";
    h << "</tr>\n";
    for (const ObjectStats& o : c.objects) {
      h << "<tr><td>" << escape(objectName(v, o.id)) << "</td>";
      statsCells(h, o.stable, "stable");
      statsCells(h, o.unstable, "unstable");
      h << "</tr>\n";
    }
    h << "</table>\n</section>\n";
  }
  if (folded) h << "</details>\n";
  if (!sweep.charts.empty()) sweepSection(h, sweep);
  h << "</body></html>\n";
  return h.str();
}

}  // namespace

void prepareOutputDir(const fs::path& dir) {
  checkOutputDir(dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw images::ImageIoError(dir.string() + ": cannot create the output folder" +
                               (ec ? ": " + ec.message() : std::string()));
  }
  try {
    files::AtomicFile probe(dir / ".truelight-write-probe");
  } catch (const files::FileWriteError& e) {
    throw images::ImageIoError(dir.string() + ": the output folder cannot be written: " + e.what());
  }
}

void checkOutputDir(const fs::path& dir) {
  // The folder itself, or the nearest of its parents that exists: the one that must be writable.
  fs::path existing = dir.empty() ? fs::path(".") : dir;
  std::error_code ec;
  while (!fs::exists(fs::symlink_status(existing, ec)) && existing.has_relative_path() &&
         existing.has_parent_path() && existing.parent_path() != existing) {
    existing = existing.parent_path();
  }
  if (!fs::exists(existing, ec)) existing = ".";
  if (!fs::is_directory(existing, ec)) {
    throw images::ImageIoError(dir.string() + ": cannot create the output folder: " +
                               existing.string() + " is not a folder");
  }
  if (access(existing.c_str(), W_OK | X_OK) != 0) {
    throw images::ImageIoError(dir.string() + ": the output folder cannot be written: " +
                               existing.string() + ": " + std::strerror(errno));
  }
}

std::string viewStem(const std::string& scene, const std::string& variant,
                     const std::string& camera) {
  return files::slug(scene) + "-" + files::slug(variant) + "-" + files::slug(camera);
}

void writeViewFiles(const fs::path& dir, ViewResult& view, const Provenance& run) {
  if (!files::isSafeStem(view.name)) {
    throw std::invalid_argument("'" + files::forTerminal(view.name) +
                                "' is not a file stem (reports::viewStem makes one)");
  }
  // A view that could not be rendered (a render stopped by its time limit) has no images: its
  // report entries name no files.
  if (view.comparison.layers.channelNames().empty()) {
    view.exrFile.clear();
    view.rasterPng.clear();
    view.referencePng.clear();
    view.heatPng.clear();
    return;
  }
  view.exrFile = view.name + ".exr";
  view.rasterPng = view.name + "-raster.png";
  view.referencePng = view.name + "-reference.png";
  view.heatPng = view.name + "-heat.png";
  for (const Provenance* p : {&run, static_cast<const Provenance*>(&view.provenance)}) {
    for (const auto& [name, value] : p->entries) view.comparison.layers.setAttribute(name, value);
  }
  const images::LayeredImage& L = view.comparison.layers;
  // The four files are independent: the previews are written while the EXR is compressed (on
  // OpenEXR's threads). RLE: measured on a 1280x720 view's 24 error layers, 164 ms for 30 MB,
  // where ZIP took 390 ms (level 1) to 900 ms (level 6) for 11 MB and PIZ 1.2 s for 21 MB.
  const std::pair<const std::string*, const char*> pngs[] = {
      {&view.rasterPng, "raster"},
      {&view.referencePng, "reference"},
      {&view.heatPng, images::kDefaultLayer}};
  std::vector<std::future<void>> previews;
  for (const auto& png : pngs) {
    previews.push_back(std::async(std::launch::async, [&dir, &L, png] {
      images::writePngPreview(dir / *png.first, L, png.second);
    }));
  }
  std::exception_ptr failure;
  try {
    images::writeExr(dir / view.exrFile, L, images::ExrCompression::kRle);
  } catch (...) {
    failure = std::current_exception();
  }
  for (auto& preview : previews) {
    try {
      preview.get();
    } catch (...) {
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

std::string againstLimit(double measured, double limit) {
  std::ostringstream s;
  if (!(measured > 0.0)) {
    s << (measured == 0.0 ? "0" : sci(measured)) << ", under the limit " << sci(limit);
    return s.str();
  }
  const bool over = measured > limit;
  const double factor = over ? measured / limit : limit / measured;
  s << sci(measured) << ", " << std::setprecision(3) << factor << "x " << (over ? "over" : "under")
    << " the limit " << sci(limit);
  return s.str();
}

std::string summaryLine(const ViewResult& v, const Thresholds& t) {
  const ViewComparison& c = v.comparison;
  std::ostringstream s;
  s << (c.pass ? "PASS " : "FAIL ") << files::forTerminal(v.scene) << "/"
    << files::forTerminal(v.variant) << "/" << files::forTerminal(v.camera) << "  stable max "
    << againstLimit(c.stable.max, t.stableMaxError) << "; unstable over tolerance "
    << againstLimit(c.unstable.fractionOver, t.unstableMaxFraction);
  return s.str();
}

Provenance runProvenance(const Provenance& provenance, const std::vector<ViewResult>& views) {
  Provenance run = provenance;
  if (!run.get("gl.renderer").empty()) return run;
  for (const ViewResult& v : views) {
    if (v.provenance.get("gl.renderer").empty()) continue;
    for (const char* key : {"gl.vendor", "gl.renderer", "gl.version"})
      run.set(key, v.provenance.get(key));
    break;
  }
  return run;
}

void writeReport(const fs::path& dir, const std::vector<ViewResult>& views,
                 const Thresholds& thresholds, const std::string& title, const SweepSection& sweep,
                 std::chrono::system_clock::time_point started, const Provenance& provenance) {
  const Provenance run = runProvenance(provenance, views);
  nlohmann::json j{{"schema", kReportSchema},
                   {"title", title},
                   {"thresholds",
                    {{"stableMaxError", thresholds.stableMaxError},
                     {"unstableTolerance", thresholds.unstableTolerance},
                     {"unstableMaxFraction", thresholds.unstableMaxFraction}}}};
  bool pass = true;
  j["views"] = nlohmann::json::array();
  for (const ViewResult& v : views) {
    pass = pass && v.comparison.pass;
    j["views"].push_back(toJson(v));
  }
  j["pass"] = pass;
  j["error"] = runError(views);
  j["provenance"] = toJson(run);
  // Names read from files may hold invalid UTF-8, which JSON cannot: replaced by U+FFFD.
  writeTextFile(dir / "report.json",
                j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  writeTextFile(dir / "junit.xml", junitXml(views, thresholds, {title, started, "", dir, run}));
  writeTextFile(dir / "index.html", html(views, thresholds, title, sweep, run));
}

}  // namespace truelight::reports
