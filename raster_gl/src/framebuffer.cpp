#include "truelight/raster_gl/framebuffer.hpp"

#include <algorithm>
#include <utility>

#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/raster_gl/gl_limits.hpp"

namespace truelight::raster_gl {

namespace {

constexpr GLsizei kMsaaSamples = 4;

}  // namespace

GLuint Framebuffer::makeTargets(bool multisampled,
                                std::array<GLuint, kAttachmentCount + 1>& buffers,
                                const std::string& label) {
  // Bind-to-edit (OpenGL 3.3 has no direct state access); the bindings are left at 0.
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(kAttachmentCount + 1, buffers.data());
  const GLsizei samples = multisampled ? kMsaaSamples : 0;
  for (int i = 0; i <= kAttachmentCount; ++i) {
    const bool depth = i == kAttachmentCount;
    // Every colour target is RGBA32F: RGB32F need not be renderable, and one format keeps the
    // read-back uniform.
    glBindRenderbuffer(GL_RENDERBUFFER, buffers[static_cast<std::size_t>(i)]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples,
                                     depth ? GL_DEPTH24_STENCIL8 : GL_RGBA32F, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER,
                              depth ? GL_DEPTH_STENCIL_ATTACHMENT : GL_COLOR_ATTACHMENT0 + i,
                              GL_RENDERBUFFER, buffers[static_cast<std::size_t>(i)]);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    // The names first, so that the destructor's release does not see a half-made object.
    const GLenum error = glGetError();
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(kAttachmentCount + 1, buffers.data());
    buffers.fill(0);
    throw GlError("framebuffer '" + label + "' (" + std::to_string(width_) + "x" +
                  std::to_string(height_) + (multisampled ? ", 4x MSAA" : "") +
                  ") is incomplete: " + framebufferStatusText(status) +
                  (error != GL_NO_ERROR ? ", " + glErrorText(error) : std::string()));
  }
  labelObject(GL_FRAMEBUFFER, fbo, label + (multisampled ? " (4x MSAA)" : ""));
  return fbo;
}

Framebuffer::Framebuffer(int width, int height, bool msaa, const std::string& label)
    : width_(width), height_(height), msaa_(msaa) {
  // Refused before anything is allocated.
  checkRenderTargetSize(queryGlLimits(), width, height, msaa ? kMsaaSamples : 1);
  try {
    drawFbo_ = makeTargets(msaa, drawBuffers_, label);
    if (msaa) resolveFbo_ = makeTargets(false, resolveBuffers_, label + " resolved");
    checkGlErrors("framebuffer '" + label + "'");
  } catch (...) {
    release();
    throw;
  }
}

Framebuffer::~Framebuffer() {
  release();
}

Framebuffer::Framebuffer(Framebuffer&& other) noexcept
    : width_(other.width_),
      height_(other.height_),
      msaa_(other.msaa_),
      drawFbo_(std::exchange(other.drawFbo_, 0)),
      resolveFbo_(std::exchange(other.resolveFbo_, 0)),
      drawBuffers_(std::exchange(other.drawBuffers_, {})),
      resolveBuffers_(std::exchange(other.resolveBuffers_, {})) {}

Framebuffer& Framebuffer::operator=(Framebuffer&& other) noexcept {
  if (this != &other) {
    release();
    width_ = other.width_;
    height_ = other.height_;
    msaa_ = other.msaa_;
    drawFbo_ = std::exchange(other.drawFbo_, 0);
    resolveFbo_ = std::exchange(other.resolveFbo_, 0);
    drawBuffers_ = std::exchange(other.drawBuffers_, {});
    resolveBuffers_ = std::exchange(other.resolveBuffers_, {});
  }
  return *this;
}

void Framebuffer::release() noexcept {
  for (GLuint* fbo : {&drawFbo_, &resolveFbo_}) {
    if (*fbo != 0) glDeleteFramebuffers(1, fbo);
    *fbo = 0;
  }
  for (auto* buffers : {&drawBuffers_, &resolveBuffers_}) {
    if ((*buffers)[0] != 0) glDeleteRenderbuffers(kAttachmentCount + 1, buffers->data());
    buffers->fill(0);
  }
}

void Framebuffer::bindForDrawing(const std::array<bool, kAttachmentCount>& written) const {
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  std::array<GLenum, kAttachmentCount> targets{};
  for (int i = 0; i < kAttachmentCount; ++i) {
    targets[static_cast<std::size_t>(i)] =
        written[static_cast<std::size_t>(i)] ? GL_COLOR_ATTACHMENT0 + i : GL_NONE;
  }
  glDrawBuffers(kAttachmentCount, targets.data());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolve() const {
  if (!msaa_) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
  for (int i = 0; i < kAttachmentCount; ++i) {
    const GLenum target = GL_COLOR_ATTACHMENT0 + i;
    glReadBuffer(target);
    glDrawBuffers(1, &target);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  checkGlErrors("MSAA resolve");
}

std::vector<float> Framebuffer::read(Attachment attachment, int channels) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolvedId());
  glReadBuffer(GL_COLOR_ATTACHMENT0 + attachment);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  const std::size_t w = static_cast<std::size_t>(width_);
  const std::size_t h = static_cast<std::size_t>(height_);
  std::vector<float> rgba(w * h * 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  checkGlErrors("reading the framebuffer");
  // GL's rows go up from the bottom; ours start at the top.
  std::vector<float> out(w * h * static_cast<std::size_t>(channels));
  for (std::size_t y = 0; y < h; ++y) {
    const float* src = &rgba[(h - 1 - y) * w * 4];
    float* dst = &out[y * w * static_cast<std::size_t>(channels)];
    for (std::size_t x = 0; x < w; ++x) {
      std::copy_n(src + 4 * x, channels, dst + x * static_cast<std::size_t>(channels));
    }
  }
  return out;
}

}  // namespace truelight::raster_gl
