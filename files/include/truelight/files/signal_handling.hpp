// SIGINT, SIGTERM and SIGHUP end a truelight command cleanly: its temporary files and folders are
// removed and its children ended (interrupt_cleanup.hpp), and it exits with 128 + the signal's
// number (130, 143, 129). The signals are blocked in every thread and taken by one thread that
// waits for them (sigwait), so the cleanup is ordinary code, not a signal handler.
#pragma once

#include <atomic>

namespace truelight::files {

// Blocks the three signals in the calling thread, and so in every thread started after it, and
// starts the thread that waits for them. Call first thing in main, before any other thread
// exists (a thread started earlier would keep them unblocked and die without the cleanup).
void handleTerminationSignals();

// While a hook is set, a SIGINT only sets *stop (a command that can stop cleanly after its
// current step: `sweep`) and clears the hook, so that a second SIGINT ends the process. nullptr
// clears the hook. SIGTERM and SIGHUP always end the process.
void setInterruptHook(std::atomic<bool>* stop);

}  // namespace truelight::files
