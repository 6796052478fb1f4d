#include "truelight/raster_gl/framebuffer.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

namespace {

constexpr GLsizei kMsaaSamples = 4;

}  // namespace

GLuint Framebuffer::makeTargets(bool multisampled,
                                std::array<GLuint, kAttachmentCount + 1>& buffers,
                                const std::string& label) {
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  glCreateRenderbuffers(kAttachmentCount + 1, buffers.data());
  const GLsizei samples = multisampled ? kMsaaSamples : 0;
  for (int i = 0; i <= kAttachmentCount; ++i) {
    const bool depth = i == kAttachmentCount;
    // Every colour target is RGBA32F: RGB32F need not be renderable, and one format keeps the
    // read-back uniform.
    glNamedRenderbufferStorageMultisample(buffers[static_cast<std::size_t>(i)], samples,
                                          depth ? GL_DEPTH24_STENCIL8 : GL_RGBA32F, width_,
                                          height_);
    glNamedFramebufferRenderbuffer(fbo,
                                   depth ? GL_DEPTH_STENCIL_ATTACHMENT : GL_COLOR_ATTACHMENT0 + i,
                                   GL_RENDERBUFFER, buffers[static_cast<std::size_t>(i)]);
  }
  const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw GlError("framebuffer '" + label + "' is incomplete (status 0x" + std::to_string(status) +
                  ")");
  }
  labelObject(GL_FRAMEBUFFER, fbo, label + (multisampled ? " (4x MSAA)" : ""));
  return fbo;
}

Framebuffer::Framebuffer(int width, int height, bool msaa, const std::string& label)
    : width_(width), height_(height), msaa_(msaa) {
  drawFbo_ = makeTargets(msaa, drawBuffers_, label);
  if (msaa) resolveFbo_ = makeTargets(false, resolveBuffers_, label + " resolved");
  checkGlErrors("framebuffer '" + label + "'");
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
  glNamedFramebufferDrawBuffers(drawFbo_, kAttachmentCount, targets.data());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolve() const {
  if (!msaa_) return;
  for (int i = 0; i < kAttachmentCount; ++i) {
    glNamedFramebufferReadBuffer(drawFbo_, GL_COLOR_ATTACHMENT0 + i);
    const GLenum target = GL_COLOR_ATTACHMENT0 + i;
    glNamedFramebufferDrawBuffers(resolveFbo_, 1, &target);
    glBlitNamedFramebuffer(drawFbo_, resolveFbo_, 0, 0, width_, height_, 0, 0, width_, height_,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  checkGlErrors("MSAA resolve");
}

std::vector<float> Framebuffer::read(Attachment attachment, int channels) const {
  const GLuint fbo = resolvedId();
  glNamedFramebufferReadBuffer(fbo, GL_COLOR_ATTACHMENT0 + attachment);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  const std::size_t w = static_cast<std::size_t>(width_);
  const std::size_t h = static_cast<std::size_t>(height_);
  std::vector<float> rgba(w * h * 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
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
