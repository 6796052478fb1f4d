#include "truelight/files/signal_handling.hpp"

#include <pthread.h>
#include <signal.h>

#include <cerrno>
#include <thread>

#include "truelight/files/interrupt_cleanup.hpp"

namespace truelight::files {

namespace {

std::atomic<std::atomic<bool>*> gInterruptHook{nullptr};

sigset_t terminationSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  return set;
}

void waitForSignals(sigset_t set) {
  for (;;) {
    int signal = 0;
    if (sigwait(&set, &signal) != 0) continue;
    if (signal == SIGINT) {
      if (std::atomic<bool>* stop = gInterruptHook.exchange(nullptr)) {
        stop->store(true);
        continue;
      }
    }
    cleanUpAndExit(128 + signal);
  }
}

}  // namespace

void handleTerminationSignals() {
  const sigset_t set = terminationSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  // A closed pipe on stdout (`truelight gate | head -1`) would otherwise end the process in the
  // middle of a write, leaving its temporaries: the write fails instead and the command goes on.
  signal(SIGPIPE, SIG_IGN);
  std::thread(waitForSignals, set).detach();
}

void setInterruptHook(std::atomic<bool>* stop) {
  gInterruptHook.store(stop);
}

}  // namespace truelight::files
