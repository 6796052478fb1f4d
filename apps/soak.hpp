// `truelight check --soak N` (a test-only loop, docs/PERFORMANCE.md "Soak"): the same view checked
// N times in one process, to show that nothing a check allocates outlives it. After each
// iteration the resident memory (VmRSS) and glibc's heap in use (mallinfo2: the bytes malloc has
// handed out and not had back) are sampled; the growth per iteration is the least-squares slope
// over the iterations after a warm-up (the first quarter, at least 5: caches, the driver's first
// allocations, the plane allocator's kept blocks).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace truelight::apps {

struct SoakSample {
  std::uint64_t residentBytes = 0;
  std::uint64_t heapBytes = 0;
};

struct SoakGrowth {
  int warmUp = 0;  // iterations left out of the fit
  double residentBytesPerIteration = 0.0;
  double heapBytesPerIteration = 0.0;
};

SoakSample sampleMemory();
SoakGrowth fitGrowth(const std::vector<SoakSample>& samples);

// Runs `once` `iterations` times, printing each sample and then the growth on stdout; exit 0.
int runSoak(int iterations, const std::function<void()>& once);

}  // namespace truelight::apps
