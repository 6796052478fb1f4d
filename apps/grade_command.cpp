#include "grade_command.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <sstream>

#include "check_command.hpp"
#include "exit_codes.hpp"
#include "reading_search.hpp"
#include "render_rt.hpp"
#include "truelight/grading/class_summary.hpp"
#include "truelight/grading/content_hash.hpp"
#include "truelight/grading/criteria.hpp"
#include "truelight/grading/evidence.hpp"
#include "truelight/grading/probe_set.hpp"
#include "truelight/grading/render_cache.hpp"
#include "truelight/grading/set_interface.hpp"
#include "truelight/grading/submission.hpp"
#include "truelight/grading/temp_dir.hpp"
#include "truelight/raster_gl/egl_context.hpp"
#include "truelight/raster_gl/program_interface.hpp"
#include "truelight/raster_gl/render_time_limit.hpp"
#include "truelight/raster_gl/shader_program.hpp"
#include "truelight/reports/report.hpp"
#include "truelight/reports/thresholds.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::apps {

namespace {

namespace fs = std::filesystem;
using grading::ProbeOutcome;

struct GradeOptions {
  std::vector<std::string> submissions, merge;
  std::string out, probes, size, thresholds, require, shard = "1/1", cache, spotAngleUnits = "deg",
                                                      fault;
  bool noCache = false, keepExr = false;
  int memoryCacheMiB = 1024;
};

// SIGINT and SIGTERM stop the run between two probes, so that the temporary folders are removed.
std::atomic<int> stopSignal{0};
extern "C" void onStopSignal(int signal) {
  stopSignal = signal;
}

void checkNotStopped() {
  if (stopSignal != 0) {
    throw BadInput("stopped by signal " + std::to_string(stopSignal.load()) +
                   ": the submissions left are not graded");
  }
}

struct LoadedProbe {
  const grading::Probe* probe = nullptr;
  scenes::Scene scene;
  int camera = 0;
  std::string sceneHash;
};

struct Run {
  grading::ProbeSet set;
  std::vector<LoadedProbe> probes;
  CheckSettings check;
  std::string build;  // truelight's version and the executable's digest: part of every key
  std::unique_ptr<grading::RenderCache> cache;
  bool keepExr = false;
};

std::string buildIdentity() {
  std::string digest = "unknown";
  try {
    digest = grading::fileSha256("/proc/self/exe");
  } catch (const std::runtime_error&) {
    // Without /proc the version alone keys the cache: delete it after rebuilding truelight.
  }
  return std::string(TRUELIGHT_VERSION) + "+" + digest.substr(0, 16);
}

// Every member of rt::ReferenceSettings is in the key: a reading or hypothesis rendered once is
// never handed out for another.
std::string referenceKey(const Run& run, const LoadedProbe& p, const rt::ReferenceSettings& rt) {
  std::ostringstream key;
  key << "truelight-grade-reference/2\nbuild " << run.build << "\nscene " << p.sceneHash
      << "\nvariant " << p.scene.variant << "\ncamera " << p.scene.cameras[p.camera].name
      << "\nsize " << run.check.width << "x" << run.check.height << "\nprobe " << p.probe->name
      << "\nhypothesis " << rt::hypothesisName(rt.hypothesis) << "\nspp " << rt.samplesPerAxis
      << "\nspecular " << rt.specularModel << "\nspot " << rt.spotModel << "\ncel " << rt.celLevels
      << "\nglassDepthWrites " << rt.glassDepthWrites << "\nspecularGate " << rt.specularGate
      << "\ncelTerms " << rt.celTerms << "\nspotAmbient " << rt.spotAmbient << "\ntextureTint "
      << rt.textureTint << "\nclampTerms " << rt.clampTerms << "\ntwoSided " << rt.twoSided
      << "\nreadingLayers " << rt.readingLayers << "\n";
  return key.str();
}

// What building a set's three programs says: the compiler's or linker's message for the first
// that fails, with the private folder's path written as the submission's ("" when all three
// link), and else what each program reads (the driver's view, raster_gl/program_interface.hpp).
// The programs are built in a render process of their own, as every render is: a process that
// has made an EGL context cannot fork a render process that makes one again (Mesa's state and
// epoxy's dispatch do not survive the fork), and a compiler that never returns is stopped there.
// What each program reads comes back as an attribute of the (1x1) image the process returns.
constexpr const char* kPrograms[] = {"phong", "edge", "sky"};

struct BuiltSet {
  std::string problem;
  grading::SetInterface interface;
};

BuiltSet buildPrograms(const fs::path& shaderDir, const std::string& shownAs,
                       double renderTimeout) {
  BuiltSet built;
  try {
    const images::LayeredImage image = raster_gl::renderWithTimeLimit(
        [&shaderDir] {
          raster_gl::EglContext context;
          images::LayeredImage out(1, 1);
          for (const char* name : kPrograms) {
            const raster_gl::ShaderProgram program(shaderDir, name);
            out.setAttribute(
                std::string("interface.") + name,
                raster_gl::interfaceText(raster_gl::readProgramInterface(program.id())));
          }
          return out;
        },
        renderTimeout < 0.0 ? raster_gl::renderTimeLimitFromEnvironment() : renderTimeout);
    for (const auto& [key, text] : image.attributes()) {  // one per program
      const std::string prefix = "interface.";
      if (key.rfind(prefix, 0) == 0) {
        built.interface[key.substr(prefix.size())] = grading::parseProgramReads(text);
      }
    }
  } catch (const raster_gl::ShaderError& e) {
    std::string message = e.what();
    const std::string prefix = shaderDir.string() + "/";
    for (std::size_t at; (at = message.find(prefix)) != std::string::npos;) {
      message.replace(at, prefix.size(), shownAs);
    }
    built.problem = message;
  } catch (const raster_gl::RenderFailed& e) {
    built.problem = std::string("building the programs: ") + e.what();
  }
  return built;
}

void fillEvidence(ProbeOutcome& o, const reports::ViewResult& view, const fs::path& probeDir,
                  const std::string& relative, bool keepExr) {
  const reports::ErrorStats& stable = view.comparison.stable;
  o.stableMax = stable.max;
  o.unstableFraction = view.comparison.unstable.fractionOver;
  o.worstX = stable.maxX;
  o.worstY = stable.maxY;
  o.rasterPng = relative + view.rasterPng;
  o.referencePng = relative + view.referencePng;
  o.heatPng = relative + view.heatPng;
  const grading::CropFiles crops =
      grading::writeCrops(probeDir, o.probe, view.comparison.layers, o.worstX, o.worstY);
  o.rasterCrop = relative + crops.raster;
  o.referenceCrop = relative + crops.reference;
  if (keepExr || !view.comparison.pass) {
    o.exr = relative + view.exrFile;
  } else {
    std::error_code ignored;
    fs::remove(probeDir / view.exrFile, ignored);
  }
}

// Whether the probe's image is exactly the reference rendered with `cause` (a single hypothesis).
bool causeAlone(const Run& run, const LoadedProbe& p, const reports::ViewResult& view,
                const std::string& cause) {
  if (cause.find('+') != std::string::npos || cause == "glass-order" || cause == "outline") {
    return false;
  }
  rt::ReferenceSettings rt;
  rt.hypothesis = rt::parseHypothesis(cause);
  RenderRequest request{p.scene, p.camera, run.check.width, run.check.height};
  const images::LayeredImage withCause = run.cache->get(
      referenceKey(run, p, rt), run.check.width, run.check.height,
      [&] { return renderReferenceUnder(request, rt); }, grading::RenderCache::Persist::MemoryOnly);
  return reports::compareViews(grading::rasterAsRender(view.comparison.layers), withCause,
                               run.check.thresholds)
      .pass;
}

ProbeOutcome runProbe(const Run& run, const LoadedProbe& p, const fs::path& shaderDir,
                      const fs::path& submissionDir) {
  ProbeOutcome o;
  o.probe = p.probe->name;
  o.stableMaxError = run.check.thresholds.stableMaxError;
  o.unstableMaxFraction = run.check.thresholds.unstableMaxFraction;
  CheckSettings settings = run.check;
  settings.gl.shaders = shaderDir.string();
  settings.reference = [&](const RenderRequest& request, const rt::ReferenceSettings& rt) {
    // The readings' families, which most submissions need, go to disk; the diagnosis's renders
    // (a hypothesis, or a reading nearest one raster) stay in memory (render_cache.hpp says why).
    const bool everyone = rt.readingLayers;
    return run.cache->get(
        referenceKey(run, p, rt), request.width, request.height,
        [&] { return renderReferenceUnder(request, rt); },
        everyone ? grading::RenderCache::Persist::Disk : grading::RenderCache::Persist::MemoryOnly);
  };
  const std::string relative = "probes/" + o.probe + "/";
  const fs::path probeDir = submissionDir / relative;
  fs::create_directories(probeDir);
  reports::ViewResult view;
  try {
    view = checkView(p.scene, p.camera, settings);
    reports::writeViewFiles(probeDir, view);
  } catch (const BadInput& e) {
    o.status = ProbeOutcome::Status::NotRun;
    o.reason = e.what();
    return o;
  }
  o.status = view.comparison.pass ? ProbeOutcome::Status::Pass : ProbeOutcome::Status::Fail;
  o.specularModel = view.diagnosis.specularModel;
  o.diagnosis = view.diagnosis.summary;
  for (const reports::Candidate& c : view.diagnosis.ranked) {
    if (o.candidates.size() == 8) break;
    o.candidates.push_back(c.name);
    o.residuals.push_back(c.residual);
  }
  if (!view.comparison.pass && view.diagnosis.explained && !view.diagnosis.ranked.empty()) {
    o.cause = view.diagnosis.ranked.front().name;
    o.causeAlone = causeAlone(run, p, view, o.cause);
  }
  fillEvidence(o, view, probeDir, relative, run.keepExr);
  return o;
}

// A submission between its extraction and its report.
struct Pending {
  grading::SubmissionInput input;
  grading::SubmissionResult result;
  std::unique_ptr<grading::TempDir> work;
  fs::path shaderDir, dir;
  grading::SetInterface interface;  // what its programs read
  bool runsProbes = false;
  double seconds = 0.0;
};

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Extracts the shader set and compiles it: a submission that cannot be graded, or whose set
// does not compile, is decided here.
Pending prepareOne(const grading::SubmissionInput& input, const fs::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  Pending s;
  s.input = input;
  s.dir = dir;
  s.result.name = input.name;
  s.result.source = input.path.string();
  s.work = std::make_unique<grading::TempDir>();
  try {
    const grading::PreparedSubmission prepared = grading::prepareSubmission(input, s.work->path());
    s.result.graded = true;
    s.result.folder = prepared.folder;
    s.result.note = prepared.note;
    s.shaderDir = prepared.shaderDir;
    const std::string shownAs = s.result.source + (input.archive ? ":" : "/") +
                                (s.result.folder.empty() ? "" : s.result.folder + "/");
    BuiltSet built = buildPrograms(prepared.shaderDir, shownAs, -1.0);
    s.result.problem = std::move(built.problem);
    s.interface = std::move(built.interface);
    if (!s.result.problem.empty()) {
      s.result.criteria =
          grading::failAll("the shaders do not compile or link: " + s.result.problem);
    }
    s.runsProbes = s.result.problem.empty();
  } catch (const grading::SubmissionError& e) {
    s.result.graded = false;
    s.result.problem = e.what();
  }
  s.seconds = since(start);
  return s;
}

// Every probe on every submission, probe by probe: the references and the hypothesis renders
// of one probe are all a stretch of the run needs, so the memory cache holds them all.
void runProbes(const Run& run, std::vector<Pending>& submissions) {
  for (const LoadedProbe& p : run.probes) {
    const auto start = std::chrono::steady_clock::now();
    int counts[3] = {0, 0, 0};
    for (Pending& s : submissions) {
      if (!s.runsProbes) continue;
      checkNotStopped();
      const auto one = std::chrono::steady_clock::now();
      s.result.probes.push_back(runProbe(run, p, s.shaderDir, s.dir));
      s.seconds += since(one);
      ++counts[static_cast<int>(s.result.probes.back().status)];
    }
    std::cout << "probe " << p.probe->name << ": " << counts[0] << " pass, " << counts[1]
              << " fail, " << counts[2] << " not run (" << since(start) << " s)\n";
    std::cout.flush();
  }
}

void finish(const Run& run, Pending& s) {
  if (s.runsProbes) {
    s.result.criteria = grading::judgeCriteria(run.set, s.result.probes);
    grading::applyMissingInputs(s.result.criteria, grading::missingInputs(s.interface));
    s.result.specularModel = grading::specularReading(s.result.probes);
  }
  s.result.seconds = s.seconds;
  grading::writeSubmissionReport(s.dir, run.set, s.result);
  s.work.reset();
}

Run prepareRun(const GradeOptions& o) {
  Run run;
  try {
    run.set = grading::loadProbeSet(o.probes.empty() ? grading::defaultProbeSetFile()
                                                     : fs::path(o.probes));
    run.check.thresholds =
        reports::loadThresholds(o.thresholds.empty() ? run.set.thresholds : fs::path(o.thresholds));
  } catch (const grading::ProbeSetError& e) {
    throw BadInput(e.what());
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  std::tie(run.check.width, run.check.height) =
      parseImageSize(o.size.empty() ? run.set.size : o.size);
  run.check.gl.spotAngleUnits = o.spotAngleUnits;
  run.check.gl.fault = o.fault;
  run.keepExr = o.keepExr;
  run.build = buildIdentity();
  for (const grading::Probe& probe : run.set.probes) {
    LoadedProbe p;
    p.probe = &probe;
    p.scene = scenes::loadScene(probe.scene, probe.variant);
    p.camera = probe.camera.empty() ? 0 : p.scene.findCamera(probe.camera);
    if (p.camera < 0) {
      throw BadInput(run.set.file.string() + ": probe " + probe.name + ": no camera '" +
                     probe.camera + "' in " + probe.scene.string());
    }
    p.sceneHash = grading::sceneContentHash(p.scene);
    run.probes.push_back(std::move(p));
  }
  const fs::path disk = o.noCache         ? fs::path()
                        : o.cache.empty() ? grading::defaultCacheDir()
                                          : fs::path(o.cache);
  run.cache = std::make_unique<grading::RenderCache>(
      disk, static_cast<std::size_t>(std::max(0, o.memoryCacheMiB)) << 20);
  return run;
}

void printVerdicts(const grading::SubmissionResult& r) {
  if (!r.graded) {
    std::cout << "NOT GRADED " << r.name << ": " << r.problem << "\n";
    return;
  }
  std::cout << "graded " << r.name << " (" << r.seconds << " s):";
  for (const grading::CriterionVerdict& v : r.criteria) {
    std::cout << " " << v.id << " " << grading::verdictName(v.verdict) << ";";
  }
  std::cout << "\n";
  std::cout.flush();
}

int exitCodeOf(const grading::ClassSummary& summary, const std::vector<std::string>& required) {
  bool ungraded = false, failed = false;
  for (const grading::SummaryRow& row : summary.rows) {
    ungraded = ungraded || !row.graded;
    failed = failed || grading::failsAny(row, required);
  }
  return ungraded ? kExitBadInput : failed ? kExitComparisonFailed : kExitSuccess;
}

void printTimes(const std::vector<double>& seconds, double total, const grading::RenderCache& c) {
  std::vector<double> sorted = seconds;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  const auto& s = c.stats();
  std::cout << "grade: " << seconds.size() << " submission(s) in " << total << " s (median "
            << median << " s a submission); references: " << s.renders << " rendered ("
            << s.renderSeconds << " s, " << (total > 0 ? 100.0 * s.renderSeconds / total : 0.0)
            << "% of the run), " << s.memoryHits << " from memory, " << s.diskHits << " from disk ("
            << s.diskSeconds << " s reading and writing), " << s.rebuilt << " rebuilt\n";
}

int runMerge(const GradeOptions& o, const std::vector<std::string>& required) {
  std::vector<fs::path> dirs(o.merge.begin(), o.merge.end());
  grading::ClassSummary merged;
  try {
    merged = grading::mergeShardFolders(dirs, o.out);
  } catch (const grading::SummaryError& e) {
    throw BadInput(e.what());
  }
  std::cout << "grade: merged " << dirs.size() << " shard(s), " << merged.rows.size()
            << " submission(s); summary: " << (fs::path(o.out) / "index.html").string() << "\n";
  return exitCodeOf(merged, required);
}

int runGrade(const GradeOptions& o) {
  std::vector<std::string> required;
  try {
    required = grading::parseCriterionList(o.require);
  } catch (const std::invalid_argument& e) {
    throw BadInput("--require: " + std::string(e.what()));
  }
  if (!o.merge.empty()) {
    if (!o.submissions.empty()) throw BadInput("--merge takes shard folders, not submissions");
    return runMerge(o, required);
  }
  if (o.submissions.empty()) throw BadInput("grade: no submission given");
  const auto start = std::chrono::steady_clock::now();
  int k = 1, n = 1;
  if (!grading::parseShard(o.shard, k, n)) {
    throw BadInput("--shard '" + o.shard + "': expected K/N with 1 <= K <= N, e.g. 2/4");
  }
  std::vector<grading::SubmissionInput> all;
  try {
    all = grading::listSubmissions(o.submissions);
  } catch (const grading::SubmissionError& e) {
    throw BadInput(e.what());
  }
  const Run run = prepareRun(o);
  reports::prepareOutputDir(o.out);
  grading::ClassSummary summary;
  summary.truelight = run.build;
  summary.probeSet = grading::sha256Hex(run.set.file.string() + "\n" + [&] {
    std::string hashes;
    for (const LoadedProbe& p : run.probes) hashes += p.probe->name + " " + p.sceneHash + "\n";
    return hashes;
  }());
  summary.shardK = k;
  summary.shardN = n;
  summary.shards = {k};
  for (const auto& input : all) summary.run.push_back(input.name);

  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  std::vector<Pending> submissions;
  for (const grading::SubmissionInput& input : grading::shardOf(all, k, n)) {
    checkNotStopped();
    const fs::path dir = fs::path(o.out) / input.name;
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    fs::create_directories(dir);
    submissions.push_back(prepareOne(input, dir));
  }
  runProbes(run, submissions);
  std::vector<double> seconds;
  for (Pending& s : submissions) {
    finish(run, s);
    printVerdicts(s.result);
    seconds.push_back(s.result.seconds);
    summary.rows.push_back(grading::summaryRowOf(s.result));
  }
  grading::writeClassSummary(o.out, summary);
  printTimes(seconds,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
             *run.cache);
  std::cout << "summary: " << (fs::path(o.out) / "index.html").string() << "\n";
  return exitCodeOf(summary, required);
}

}  // namespace

void addGradeCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<GradeOptions>();
  CLI::App* c = app.add_subcommand(
      "grade",
      "Grade TP2 submissions (shader folders or zips): a verdict per criterion for each, with "
      "evidence, and a class summary (exit 0 all graded, 1 a --require criterion fails, 2 a "
      "submission could not be graded)");
  c->add_option("SUBMISSION", o->submissions, "A submission: a .zip file or a folder");
  c->add_option("--out", o->out, "The folder to write the reports into")->required();
  c->add_option("--require", o->require,
                "Criteria that must not fail (exit 1 otherwise), comma-separated: E10,E11");
  c->add_option("--shard", o->shard, "Grade the submissions i with i mod N == K-1 only")
      ->capture_default_str();
  c->add_option("--merge", o->merge, "Join the summaries of these shard folders into --out");
  c->add_option("--probes", o->probes, "The probe set (default: scenes/probes/probes.json)");
  c->add_option("--size", o->size, "The probes' image size, WIDTHxHEIGHT (default: the set's)");
  c->add_option("--thresholds", o->thresholds, "The thresholds file (default: the set's)");
  c->add_option("--cache", o->cache,
                "The reference cache's folder (default: ~/.cache/truelight/references)");
  c->add_flag("--no-cache", o->noCache, "Keep references in memory only, for this run");
  c->add_option("--memory-cache", o->memoryCacheMiB, "MiB of references kept in memory")
      ->capture_default_str();
  c->add_flag("--keep-exr", o->keepExr, "Keep every probe's error EXR (default: failing ones)");
  c->add_option("--spot-angle-units", o->spotAngleUnits,
                "The unit of SpotLight.openingAngle handed to the shaders")
      ->check(CLI::IsMember({"deg", "rad"}))
      ->capture_default_str();
  c->add_option("--fault", o->fault, "For tests: render with a deliberate mistake")->group("");
  c->callback([o, &run] { run = [o] { return runGrade(*o); }; });
}

}  // namespace truelight::apps
