// What an interrupted command undoes: the temporary files and folders it is writing and the child
// processes it has started. Every temporary is registered while the registry's lock is held, from
// the moment it exists until it is renamed into place or removed, and the cleanup takes the same
// lock: it never sees a temporary half created or half renamed. signal_handling.hpp calls the
// cleanup on SIGINT, SIGTERM and SIGHUP.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace truelight::files {

using CleanupLock = std::unique_lock<std::mutex>;
using TemporaryId = std::uint64_t;

// The registry's lock: held while a temporary is created and registered, and while it is renamed
// into place and dropped.
CleanupLock lockCleanup();

// Registers `path` (a file, or a folder removed with everything in it) for removal should the
// command be interrupted. The caller holds `lock`.
TemporaryId addTemporary(const CleanupLock& lock, std::filesystem::path path, bool folder);
void dropTemporary(const CleanupLock& lock, TemporaryId id);

// The temporaries registered now (tests).
std::vector<std::filesystem::path> registeredTemporaries();

// Starts `argv[0]` (a path, no shell) with `argv`, the signals this process blocks unblocked and
// at their default action, registered so that the cleanup ends it first. Throws
// std::runtime_error when it cannot be started.
pid_t startChildProcess(const std::vector<std::string>& argv);
// Waits for a child started by startChildProcess and drops it; its wait status.
int waitChildProcess(pid_t pid);

// Ends the registered children (SIGTERM, then SIGKILL after 2 s), removes every registered
// temporary and ends the process with `exitCode`, without running destructors or atexit
// handlers, which other threads may still be using. The lock is taken and never released.
[[noreturn]] void cleanUpAndExit(int exitCode);

}  // namespace truelight::files
