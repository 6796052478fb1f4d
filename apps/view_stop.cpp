#include "view_stop.hpp"

#include <cctype>
#include <chrono>
#include <utility>

#include "truelight/raster_gl/environment_error.hpp"

namespace truelight::apps {

namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The FILE of "FILE:LINE: PROBLEM" (the first ":DIGITS: " of the line), "" where there is none.
std::string locatedFile(const std::string& line) {
  for (std::size_t colon = line.find(':'); colon != std::string::npos;
       colon = line.find(':', colon + 1)) {
    std::size_t end = colon + 1;
    while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
    if (end > colon + 1 && line.compare(end, 2, ": ") == 0) return line.substr(0, colon);
  }
  return "";
}

}  // namespace

RenderInputError::RenderInputError(const std::string& message, std::string type, std::string file,
                                   std::string log)
    : BadInput(message), type_(std::move(type)), file_(std::move(file)), log_(std::move(log)) {}

RenderInputError shaderInputError(const std::string& what) {
  const std::size_t newline = what.find('\n');
  std::string first = what.substr(0, newline);
  const std::string log = newline == std::string::npos ? "" : what.substr(newline + 1);
  const std::string compile = ": does not compile:", link = ": do not link:",
                    missing = ": no such shader file";
  if (endsWith(first, compile)) {
    return {what, "shader-compile", first.substr(0, first.size() - compile.size()), log};
  }
  if (endsWith(first, link)) {
    // "VS + FS": the fragment shader is the file reported (its outputs and inputs are what a
    // link checks against the vertex shader's); the message names both.
    const std::string both = first.substr(0, first.size() - link.size());
    const std::size_t plus = both.rfind(" + ");
    return {what, "shader-link", plus == std::string::npos ? both : both.substr(plus + 3), log};
  }
  if (endsWith(first, missing)) {
    return {what, "shader-missing", first.substr(0, first.size() - missing.size())};
  }
  return {what, "shader-source", locatedFile(first), log};
}

std::exception_ptr runView(const std::function<void()>& work, reports::ViewResult& view) {
  std::exception_ptr stopped;
  const auto start = std::chrono::steady_clock::now();
  try {
    work();
    return nullptr;
  } catch (const RenderInputError& e) {
    stopped = std::current_exception();
    const std::string what = e.what();
    view.error = what.substr(0, what.find('\n'));
    if (!view.error.empty() && view.error.back() == ':') view.error.pop_back();
    view.errorType = e.type();
    view.errorFile = e.file();
    view.errorLog = e.log();
  } catch (const EnvironmentError& e) {
    stopped = std::current_exception();
    view.error = std::string("this machine cannot render: ") + e.what();
    view.errorType = "environment";
    view.errorFile.clear();
    view.errorLog.clear();
  }
  view.diagnosis.summary = view.error;
  view.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stopped;
}

bool stopsEveryView(const reports::ViewResult& view) {
  return !view.error.empty() &&
         (view.errorType == "environment" || view.errorType.rfind("shader-", 0) == 0);
}

}  // namespace truelight::apps
