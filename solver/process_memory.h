#ifndef CDSP_SOLVER_PROCESS_MEMORY_H_
#define CDSP_SOLVER_PROCESS_MEMORY_H_

namespace cdsp {

/// This process's resident memory now, in MB (/proc/self/statm); 0 when
/// unknown.
double CurrentMemoryMb();

/// What the machine can still give, in MB: MemAvailable (/proc/meminfo),
/// or less when a cgroup's limit leaves less (memory.max − memory.current);
/// 0 when unknown.
double AvailableMemoryMb();

/// This process's peak resident memory so far, in MB (getrusage).
double PeakMemoryMb();

}  // namespace cdsp

#endif  // CDSP_SOLVER_PROCESS_MEMORY_H_
