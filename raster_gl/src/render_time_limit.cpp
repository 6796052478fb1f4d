#include "truelight/raster_gl/render_time_limit.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <sstream>

#include "truelight/raster_gl/block_layout.hpp"
#include "truelight/raster_gl/environment_error.hpp"
#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/raster_gl/gl_limits.hpp"
#include "truelight/raster_gl/shader_program.hpp"

namespace truelight::raster_gl {

namespace {

using Clock = std::chrono::steady_clock;

// What the child sends first: the image follows `kImage`, a message every other kind.
enum class Outcome : std::uint8_t {
  kImage,
  kShaderError,
  kBlockLayoutError,
  kSpotSlotsError,  // the message: "SLOTS NEEDED"
  kGlLimitError,
  kGlError,
  kEnvironmentError,
  kInvalidArgument,
  kOtherError,
};

// ---- The child's side: blocking writes; a parent gone means SIGPIPE (or PR_SET_PDEATHSIG),
// which ends the child.

void writeAll(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

template <typename T>
void writeValue(int fd, T value) {
  writeAll(fd, &value, sizeof value);
}

void writeText(int fd, const std::string& text) {
  writeValue<std::uint32_t>(fd, static_cast<std::uint32_t>(text.size()));
  writeAll(fd, text.data(), text.size());
}

void sendImage(int fd, const images::LayeredImage& image) {
  writeValue(fd, Outcome::kImage);
  writeValue<std::int32_t>(fd, image.width());
  writeValue<std::int32_t>(fd, image.height());
  writeValue<std::uint32_t>(fd, static_cast<std::uint32_t>(image.channelNames().size()));
  for (const std::string& name : image.channelNames()) {
    writeText(fd, name);
    const images::Plane& plane = image.channel(name);
    writeAll(fd, plane.data(), plane.size() * sizeof(float));
  }
  writeValue<std::uint32_t>(fd, static_cast<std::uint32_t>(image.attributes().size()));
  for (const auto& [name, value] : image.attributes()) {
    writeText(fd, name);
    writeText(fd, value);
  }
}

void sendError(int fd, Outcome outcome, const char* message) {
  writeValue(fd, outcome);
  writeText(fd, message);
}

// The result goes into `fd`, a memory file (no reader to wait for, however large the image);
// one byte on `done` then tells the parent it is complete.
[[noreturn]] void runChild(const std::function<images::LayeredImage()>& render, int fd, int done,
                           pid_t parent) {
  // Ended with the parent, whatever ends it; the parent's handlers (which clean up its own
  // files) are not the child's.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(4);
  for (int number : {SIGINT, SIGTERM, SIGHUP}) ::signal(number, SIG_DFL);
  try {
    sendImage(fd, render());
  } catch (const ShaderError& e) {
    sendError(fd, Outcome::kShaderError, e.what());
  } catch (const SpotSlotsError& e) {
    sendError(fd, Outcome::kSpotSlotsError,
              (std::to_string(e.slots()) + " " + std::to_string(e.needed())).c_str());
  } catch (const BlockLayoutError& e) {
    sendError(fd, Outcome::kBlockLayoutError, e.what());
  } catch (const GlLimitError& e) {
    sendError(fd, Outcome::kGlLimitError, e.what());
  } catch (const GlError& e) {
    sendError(fd, Outcome::kGlError, e.what());
  } catch (const EnvironmentError& e) {
    sendError(fd, Outcome::kEnvironmentError, e.what());
  } catch (const std::invalid_argument& e) {
    sendError(fd, Outcome::kInvalidArgument, e.what());
  } catch (const std::exception& e) {
    sendError(fd, Outcome::kOtherError, e.what());
  }
  writeValue<std::uint8_t>(done, 1);
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  // No destructors or atexit handlers: they belong to the parent's copy of the program.
  _exit(0);
}

// ---- The parent's side: every read waits at most until the deadline.

class ChildReader {
 public:
  // `fd` is the child's pipe (its end means the child's death) or the memory file of its result
  // (whose end, before the result is complete, means a truncated result).
  ChildReader(pid_t child, int fd, bool pipe, Clock::time_point deadline, double seconds)
      : child_(child), fd_(fd), pipe_(pipe), deadline_(deadline), seconds_(seconds) {}

  void read(void* data, std::size_t size) {
    char* p = static_cast<char*>(data);
    while (size > 0) {
      waitForData();
      const ssize_t n = ::read(fd_, p, size);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw RenderFailed("reading the render process's result: " + errorText());
      if (n == 0) throw RenderFailed(pipe_ ? deathText() : "the render's result is truncated");
      p += n;
      size -= static_cast<std::size_t>(n);
    }
  }

  template <typename T>
  T value() {
    T v{};
    read(&v, sizeof v);
    return v;
  }

  std::string text() {
    std::string s(value<std::uint32_t>(), '\0');
    read(s.data(), s.size());
    return s;
  }

 private:
  void waitForData() {
    for (;;) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
      if (left <= 0) {
        throw RenderFailed("the shaders did not finish in " + secondsText(seconds_) +
                           " (the render process was stopped; --render-timeout or " +
                           kRenderTimeLimitVariable + " sets the limit)");
      }
      pollfd p{fd_, POLLIN, 0};
      const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
      if (ready > 0) return;
      if (ready < 0 && errno != EINTR) throw RenderFailed("waiting for the render: " + errorText());
    }
  }

  static std::string errorText() { return std::strerror(errno); }

  // Why the child closed its end without a result.
  std::string deathText() const {
    int status = 0;
    while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
    if (WIFSIGNALED(status)) {
      const int signal = WTERMSIG(status);
      const char* name = strsignal(signal);
      return "the render process died (signal " + std::to_string(signal) + ", " +
             (name != nullptr ? name : "?") + "): the GL driver crashed";
    }
    return "the render process exited with status " +
           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + " and no result";
  }

 public:
  // Kills the child unless it already ended, and reaps it.
  void finish(bool kill) {
    if (reaped_) return;
    if (kill) ::kill(child_, SIGKILL);
    int status = 0;
    while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
  }

 private:
  pid_t child_;
  int fd_;
  bool pipe_;
  Clock::time_point deadline_;
  double seconds_;
  mutable bool reaped_ = false;
};

[[noreturn]] void rethrow(Outcome outcome, const std::string& message) {
  switch (outcome) {
    case Outcome::kShaderError:
      throw ShaderError(message);
    case Outcome::kBlockLayoutError:
      throw BlockLayoutError(message);
    case Outcome::kSpotSlotsError: {
      int slots = 0, needed = 0;
      std::istringstream(message) >> slots >> needed;
      throw SpotSlotsError(slots, needed);
    }
    case Outcome::kGlLimitError:
      throw GlLimitError(message);
    case Outcome::kGlError:
      throw GlError(message);
    case Outcome::kEnvironmentError:
      throw EnvironmentError(message);
    case Outcome::kInvalidArgument:
      throw std::invalid_argument(message);
    default:
      throw std::runtime_error(message);
  }
}

images::LayeredImage receiveImage(ChildReader& reader) {
  const auto width = reader.value<std::int32_t>();
  const auto height = reader.value<std::int32_t>();
  const auto channels = reader.value<std::uint32_t>();
  images::LayeredImage image(width, height);
  for (std::uint32_t c = 0; c < channels; ++c) {
    const std::string name = reader.text();
    const std::size_t dot = name.rfind('.');
    image.addLayer(name.substr(0, dot), {name.substr(dot + 1)});
    images::Plane& plane = image.channel(name);
    reader.read(plane.data(), plane.size() * sizeof(float));
  }
  const auto attributes = reader.value<std::uint32_t>();
  for (std::uint32_t a = 0; a < attributes; ++a) {
    const std::string name = reader.text();
    image.setAttribute(name, reader.text());
  }
  return image;
}

}  // namespace

double renderTimeLimitFromEnvironment() {
  const char* value = std::getenv(kRenderTimeLimitVariable);
  if (value == nullptr || *value == '\0') return kDefaultRenderTimeLimitSeconds;
  char* end = nullptr;
  const double seconds = std::strtod(value, &end);
  if (end == value || *end != '\0' || !std::isfinite(seconds) || seconds < 0.0) {
    throw std::invalid_argument(std::string(kRenderTimeLimitVariable) + "='" + value +
                                "': expected a number of seconds, 0 or more (0: no limit)");
  }
  return seconds;
}

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", seconds);
  return text;
}

images::LayeredImage renderWithTimeLimit(const std::function<images::LayeredImage()>& render,
                                         double seconds) {
  if (seconds <= 0.0) return render();
  // The image through a pipe would cost a context switch per pipe buffer (64 KiB: 250 for a
  // 640x360 frame, each a wait for the scheduler on a loaded machine): it goes through a memory
  // file instead, and the pipe carries only "done" (or, closed early, the child's death).
  const int data = memfd_create("truelight render", MFD_CLOEXEC);
  int fds[2];
  if (data < 0 || pipe2(fds, O_CLOEXEC) != 0) {
    const std::string why = std::strerror(errno);
    if (data >= 0) close(data);
    throw std::runtime_error("cannot make the render process's pipe and memory file: " + why);
  }
  // Whatever the parent has buffered must not be written twice (once by each copy).
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(std::min(seconds, 1e9)));
  const pid_t child = fork();
  if (child < 0) {
    const std::string why = std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    close(data);
    throw std::runtime_error("cannot start the render process: " + why);
  }
  if (child == 0) {
    close(fds[0]);
    runChild(render, data, fds[1], parent);
  }
  close(fds[1]);
  ChildReader done(child, fds[0], true, deadline, seconds);
  ChildReader result(child, data, false, deadline, seconds);
  Outcome outcome = Outcome::kOtherError;
  std::string message;
  std::optional<images::LayeredImage> image;
  try {
    done.value<std::uint8_t>();
    if (lseek(data, 0, SEEK_SET) != 0) throw RenderFailed("cannot read the render's result");
    outcome = result.value<Outcome>();
    if (outcome == Outcome::kImage) {
      image.emplace(receiveImage(result));
    } else {
      message = result.text();
    }
  } catch (...) {
    // Out of time, or a result that cannot be read: the child goes, whatever it was doing.
    done.finish(true);
    close(fds[0]);
    close(data);
    throw;
  }
  done.finish(false);
  close(fds[0]);
  close(data);
  if (!image) rethrow(outcome, message);
  return std::move(*image);
}

}  // namespace truelight::raster_gl
