#include "cdsp/solver/process_memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace cdsp {

double CurrentMemoryMb() {
  long pages = 0, resident = 0;
  if (std::FILE* file = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(file, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(file);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1048576.0);
}

namespace {

// The first number in `path`; false when the file is missing or holds none
// (a cgroup without a limit says "max").
bool ReadNumber(const char* path, double* value) {
  std::FILE* file = std::fopen(path, "r");
  if (file == nullptr) return false;
  const bool read = std::fscanf(file, "%lf", value) == 1;
  std::fclose(file);
  return read;
}

}  // namespace

double AvailableMemoryMb() {
  double available = 0;
  if (std::FILE* file = std::fopen("/proc/meminfo", "r")) {
    char key[64];
    double kb = 0;
    while (std::fscanf(file, "%63s %lf kB", key, &kb) == 2)
      if (std::string(key) == "MemAvailable:") available = kb / 1024;
    std::fclose(file);
  }
  double max = 0, current = 0;
  if (ReadNumber("/sys/fs/cgroup/memory.max", &max) &&
      ReadNumber("/sys/fs/cgroup/memory.current", &current)) {
    const double cgroup_free = std::max((max - current) / 1048576, 0.0);
    if (available == 0 || cgroup_free < available) available = cgroup_free;
  }
  return available;
}

double PeakMemoryMb() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

double AutoCholeskyLimitMb(double limit_mb, double available_mb,
                           double held_mb) {
  if (limit_mb > 0) return limit_mb;
  return available_mb > 0 ? 0.5 * (available_mb + held_mb) : 0;
}

}  // namespace cdsp
