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

/// The memory a solve with sparse Cholesky may take under
/// LinearSolver::kAuto, in MB: `limit_mb` when set (> 0), else half of
/// what the machine has (`available_mb`, plus `held_mb` the process holds),
/// since a factor that fills the machine leaves nothing to anything else
/// on it; 0 (no limit) when the machine's memory is unknown.
double AutoCholeskyLimitMb(double limit_mb, double available_mb,
                           double held_mb);

}  // namespace cdsp

#endif  // CDSP_SOLVER_PROCESS_MEMORY_H_
