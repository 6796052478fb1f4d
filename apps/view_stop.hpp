// Why a view could not run, as the report shows it: `check` and `gate` still write junit.xml,
// report.json and index.html when a view's shaders do not compile or this machine cannot render
// (docs/REPORTS.md), with the error's type, the file at fault and the compiler's log.
#pragma once

#include <exception>
#include <functional>
#include <string>

#include "render_request.hpp"
#include "truelight/reports/report.hpp"

namespace truelight::apps {

// Bad input found by rendering a view (exit 2): its shaders are missing, do not compile or link,
// cannot hold the scene's data, or the view exceeds the GL implementation's limits.
class RenderInputError : public BadInput {
 public:
  // type: "shader-missing", "shader-source", "shader-compile", "shader-link", "block-layout" or
  // "gl-limit"; file: the file at fault ("" where none); log: the compiler's or linker's log.
  RenderInputError(const std::string& message, std::string type, std::string file = {},
                   std::string log = {});
  const std::string& type() const { return type_; }
  const std::string& file() const { return file_; }
  const std::string& log() const { return log_; }

 private:
  std::string type_, file_, log_;
};

// raster_gl::ShaderError's message (raster_gl/shader_program.cpp writes "FILE: does not
// compile:\nLOG", "VS + FS: do not link:\nLOG", "FILE: no such shader file", or the #include
// error "FILE:LINE: PROBLEM") as a RenderInputError of the matching type.
RenderInputError shaderInputError(const std::string& what);

// Runs `work`. Where it throws a RenderInputError or an EnvironmentError, fills view's error
// fields from it (type "environment" for the latter) and returns the exception, for the caller
// to rethrow once the report is written; any other exception goes through. Null otherwise.
std::exception_ptr runView(const std::function<void()>& work, reports::ViewResult& view);

// Whether the error of `view` stops every view of the run alike (the shader set, or the machine),
// so that the views after it are not rendered but reported with the same error.
bool stopsEveryView(const reports::ViewResult& view);

}  // namespace truelight::apps
