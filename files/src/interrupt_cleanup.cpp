#include "truelight/files/interrupt_cleanup.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace truelight::files {

namespace {

struct Temporary {
  std::filesystem::path path;
  bool folder = false;
};

struct Registry {
  std::mutex mutex;
  std::map<TemporaryId, Temporary> temporaries;
  std::vector<pid_t> children;
  TemporaryId next = 1;
};

Registry& registry() {
  static Registry* const instance = new Registry;  // never destroyed: the cleanup may run late
  return *instance;
}

// Waits up to `seconds` for every child in `children` to end; the ones still running.
std::vector<pid_t> reap(std::vector<pid_t> children, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!children.empty() && std::chrono::steady_clock::now() < end) {
    for (auto it = children.begin(); it != children.end();) {
      const pid_t done = waitpid(*it, nullptr, WNOHANG);
      it = done == *it || (done < 0 && errno == ECHILD) ? children.erase(it) : it + 1;
    }
    if (!children.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return children;
}

}  // namespace

CleanupLock lockCleanup() {
  return CleanupLock(registry().mutex);
}

TemporaryId addTemporary(const CleanupLock& /*lock*/, std::filesystem::path path, bool folder) {
  Registry& r = registry();
  const TemporaryId id = r.next++;
  r.temporaries.emplace(id, Temporary{std::move(path), folder});
  return id;
}

void dropTemporary(const CleanupLock& /*lock*/, TemporaryId id) {
  registry().temporaries.erase(id);
}

std::vector<std::filesystem::path> registeredTemporaries() {
  const CleanupLock lock = lockCleanup();
  std::vector<std::filesystem::path> paths;
  for (const auto& [id, temporary] : registry().temporaries) paths.push_back(temporary.path);
  return paths;
}

pid_t startChildProcess(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, reset;
  sigemptyset(&none);
  sigemptyset(&reset);
  for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&reset, s);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &reset);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const CleanupLock lock = lockCleanup();
  pid_t pid = 0;
  const int error = posix_spawn(&pid, args[0], nullptr, &attributes, args.data(), environ);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    throw std::runtime_error(argv[0] + ": cannot start it: " + std::strerror(error));
  }
  registry().children.push_back(pid);
  return pid;
}

int waitChildProcess(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const CleanupLock lock = lockCleanup();
  std::erase(registry().children, pid);
  return status;
}

void cleanUpAndExit(int exitCode) {
  Registry& r = registry();
  r.mutex.lock();  // never released: the process ends here
  for (const pid_t child : r.children) kill(child, SIGTERM);
  for (const pid_t child : reap(r.children, 2.0)) kill(child, SIGKILL);
  reap(r.children, 1.0);
  for (const auto& [id, temporary] : r.temporaries) {
    std::error_code ignored;
    if (temporary.folder) {
      std::filesystem::remove_all(temporary.path, ignored);
    } else {
      unlink(temporary.path.c_str());
    }
  }
  _exit(exitCode);
}

}  // namespace truelight::files
