#include "soak.hpp"

#include <malloc.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>

#include "exit_codes.hpp"

namespace truelight::apps {

namespace {

double slope(const std::vector<double>& y, std::size_t from) {
  const std::size_t n = y.size() - from;
  if (n < 2) return 0.0;
  double meanX = 0.0, meanY = 0.0;
  for (std::size_t i = from; i < y.size(); ++i) {
    meanX += static_cast<double>(i);
    meanY += y[i];
  }
  meanX /= static_cast<double>(n);
  meanY /= static_cast<double>(n);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = from; i < y.size(); ++i) {
    sxy += (static_cast<double>(i) - meanX) * (y[i] - meanY);
    sxx += (static_cast<double>(i) - meanX) * (static_cast<double>(i) - meanX);
  }
  return sxy / sxx;
}

}  // namespace

SoakSample sampleMemory() {
  SoakSample sample;
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) sample.residentBytes = std::stoull(line.substr(6)) * 1024;
  }
  const struct mallinfo2 info = mallinfo2();
  sample.heapBytes = info.uordblks + info.hblkhd;
  return sample;
}

SoakGrowth fitGrowth(const std::vector<SoakSample>& samples) {
  SoakGrowth growth;
  growth.warmUp =
      std::min(static_cast<int>(samples.size()), std::max(5, static_cast<int>(samples.size()) / 4));
  std::vector<double> resident, heap;
  for (const SoakSample& s : samples) {
    resident.push_back(static_cast<double>(s.residentBytes));
    heap.push_back(static_cast<double>(s.heapBytes));
  }
  growth.residentBytesPerIteration = slope(resident, static_cast<std::size_t>(growth.warmUp));
  growth.heapBytesPerIteration = slope(heap, static_cast<std::size_t>(growth.warmUp));
  return growth;
}

int runSoak(int iterations, const std::function<void()>& once) {
  std::vector<SoakSample> samples;
  for (int i = 1; i <= iterations; ++i) {
    once();
    samples.push_back(sampleMemory());
    std::cout << "soak: iteration " << i << " resident " << samples.back().residentBytes << " heap "
              << samples.back().heapBytes << std::endl;  // flushed: read while it runs
  }
  const SoakGrowth growth = fitGrowth(samples);
  std::cout << "soak: " << iterations << " iterations, after " << growth.warmUp
            << " of warm-up: resident " << growth.residentBytesPerIteration
            << " bytes/iteration, heap " << growth.heapBytesPerIteration << " bytes/iteration\n";
  return kExitSuccess;
}

}  // namespace truelight::apps
