#include "truelight/raster_gl/viewer.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "truelight/images/layered_image.hpp"
#include "truelight/raster_gl/environment_error.hpp"
#include "truelight/raster_gl/framebuffer.hpp"
#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::raster_gl {

namespace {

// GLFW's library and one window with its GL 3.3 core context (or later: drivers may give more),
// current on this thread.
class GlfwWindow {
 public:
  GlfwWindow(int width, int height, const std::string& title) {
    glfwSetErrorCallback([](int code, const char* text) {
      std::cerr << "truelight view: GLFW error " << code << ": " << text << "\n";
    });
    if (glfwInit() != GLFW_TRUE) throw EnvironmentError("cannot initialize GLFW (no display?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
      glfwTerminate();
      throw EnvironmentError("cannot open a window with an OpenGL 3.3 core context");
    }
    glfwMakeContextCurrent(window_);
    if (epoxy_gl_version() < 33) {
      const std::string version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
      glfwDestroyWindow(window_);
      glfwTerminate();
      throw EnvironmentError("asked for an OpenGL 3.3 core window, the driver made OpenGL " +
                             version);
    }
    glfwSwapInterval(0);
  }
  ~GlfwWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

class ImGuiSession {
 public:
  explicit ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working folder
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// The window's back buffer as a PNG (what the user sees, panel included).
void saveWindow(const std::filesystem::path& file, int width, int height) {
  std::vector<float> rgba(static_cast<std::size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
  checkGlErrors("reading the window");
  images::LayeredImage image(width, height);
  image.addLayer("color", {"R", "G", "B", "A"});
  const char* names[] = {"color.R", "color.G", "color.B", "color.A"};
  for (int c = 0; c < 4; ++c) {
    images::Plane& plane = image.channel(names[c]);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        // GL rows go up; the image's go down. The window is opaque whatever its alpha says.
        const float v = rgba[(static_cast<std::size_t>(height - 1 - y) * width + x) * 4 + c];
        plane[static_cast<std::size_t>(y) * width + x] = c == 3 ? 1.0f : v;
      }
    }
  }
  images::writePngPreview(file, image, "color");
  std::cout << file.string() << "\n";
}

// The course's camera controls, for one frame of `seconds`.
void moveCamera(GLFWwindow* window, CameraPose& pose, double seconds, glm::dvec2& lastCursor) {
  const bool fast = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
  const float step = static_cast<float>(seconds) * (fast ? 15.0f : 4.0f);
  const float yaw = glm::radians(pose.yawDegrees);
  // rotateY(yaw) applied to the view's -Z and +X.
  const glm::vec3 forward(-std::sin(yaw), 0.0f, -std::cos(yaw));
  const glm::vec3 right(std::cos(yaw), 0.0f, -std::sin(yaw));
  const auto held = [window](int key) { return glfwGetKey(window, key) == GLFW_PRESS; };
  if (held(GLFW_KEY_W)) pose.position += step * forward;
  if (held(GLFW_KEY_S)) pose.position -= step * forward;
  if (held(GLFW_KEY_D)) pose.position += step * right;
  if (held(GLFW_KEY_A)) pose.position -= step * right;
  if (held(GLFW_KEY_E)) pose.position.y += step;
  if (held(GLFW_KEY_Q)) pose.position.y -= step;
  glm::dvec2 cursor;
  glfwGetCursorPos(window, &cursor.x, &cursor.y);
  if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS &&
      !ImGui::GetIO().WantCaptureMouse) {
    const glm::dvec2 delta = cursor - lastCursor;
    pose.yawDegrees -= static_cast<float>(delta.x) * 0.2f;
    pose.pitchDegrees =
        std::clamp(pose.pitchDegrees - static_cast<float>(delta.y) * 0.2f, -89.0f, 89.0f);
  }
  lastCursor = cursor;
}

struct ViewState {
  bool night = false;
  bool cel = true;
  bool outlines = true;
  bool saveRequested = false;
};

}  // namespace

void runViewer(const ViewerOptions& options) {
  const std::string dayVariant = options.variant == "night" ? "default" : options.variant;
  const scenes::Scene day = scenes::loadScene(options.sceneFile, dayVariant);
  std::optional<scenes::Scene> night;
  if (std::find(day.variants.begin(), day.variants.end(), "night") != day.variants.end()) {
    night.emplace(scenes::loadScene(options.sceneFile, "night"));
  }
  GlfwWindow window(options.width, options.height, "truelight view: " + day.name);
  const ImGuiSession imgui(window.get());

  ViewState state;
  state.night = options.variant == "night" && night;
  state.cel = options.renderer.cel;
  state.outlines = options.renderer.outlines;
  const auto makeRenderer = [&] {
    auto renderer = std::make_unique<SceneRenderer>(state.night ? *night : day, options.renderer);
    renderer->setCel(state.cel);
    renderer->setOutlines(state.outlines);
    return renderer;
  };
  std::unique_ptr<SceneRenderer> renderer = makeRenderer();
  CameraPose pose = CameraPose::from(day.cameras.at(static_cast<std::size_t>(options.camera)));
  std::optional<Framebuffer> target;
  glm::dvec2 lastCursor(0.0);
  auto last = std::chrono::steady_clock::now();
  double frameMs = 0.0;
  FrameStats stats;
  for (int frame = 1; !glfwWindowShouldClose(window.get()); ++frame) {
    glfwPollEvents();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window.get(), &width, &height);
    if (width < 1 || height < 1) continue;  // minimized
    if (!target || target->width() != width || target->height() != height) {
      target.emplace(width, height, false, "view target");
    }
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    frameMs = 0.9 * frameMs + 0.1 * seconds * 1e3;
    moveCamera(window.get(), pose, seconds, lastCursor);

    stats = renderer->draw(*target, pose);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target->resolvedId());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.6f);
    ImGui::Begin("truelight", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    const bool wasNight = state.night;
    if (night) ImGui::Checkbox("night (N)", &state.night);
    if (ImGui::Checkbox("cel shading (C)", &state.cel)) renderer->setCel(state.cel);
    if (ImGui::Checkbox("outlines (O)", &state.outlines)) renderer->setOutlines(state.outlines);
    if (ImGui::Button("screenshot (F12)")) state.saveRequested = true;
    ImGui::Text("frame %.2f ms", frameMs);
    ImGui::Text("draws %d, clears %d", stats.drawCalls, stats.clears);
    ImGui::Text("programs %d, textures %d", stats.counters.programs, stats.counters.textures);
    ImGui::Text("vertex arrays %d, buffers %d", stats.counters.vertexArrays,
                stats.counters.buffers);
    ImGui::Text("enables %d", stats.counters.enables);
    ImGui::Text("camera %.1f %.1f %.1f, yaw %.0f, pitch %.0f", pose.position.x, pose.position.y,
                pose.position.z, pose.yawDegrees, pose.pitchDegrees);
    ImGui::End();
    // ImGui 1.86's GLFW backend indexes its keys by GLFW key codes.
    if (!ImGui::GetIO().WantCaptureKeyboard) {
      if (ImGui::IsKeyPressed(GLFW_KEY_N) && night) state.night = !state.night;
      if (ImGui::IsKeyPressed(GLFW_KEY_C)) renderer->setCel(state.cel = !state.cel);
      if (ImGui::IsKeyPressed(GLFW_KEY_O)) renderer->setOutlines(state.outlines = !state.outlines);
      if (ImGui::IsKeyPressed(GLFW_KEY_F12) || ImGui::IsKeyPressed(GLFW_KEY_P)) {
        state.saveRequested = true;
      }
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    checkGlErrors("view frame");

    if (!options.screenshot.empty() && frame >= options.screenshotFrames) {
      saveWindow(options.screenshot, width, height);
      return;
    }
    if (state.saveRequested) {
      saveWindow("truelight-view-" + std::to_string(frame) + ".png", width, height);
      state.saveRequested = false;
    }
    glfwSwapBuffers(window.get());
    if (state.night != wasNight) renderer = makeRenderer();
  }
}

}  // namespace truelight::raster_gl
