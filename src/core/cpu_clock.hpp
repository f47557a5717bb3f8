#pragma once
/// \file CPU-time clocks (Linux clock_gettime): robust to other jobs on a shared machine, unlike wall time.
namespace hw {

/// CPU time used by the calling thread, s.
double thread_cpu_s();
/// CPU time used by every thread of the process, s.
double process_cpu_s();

}  // namespace hw
