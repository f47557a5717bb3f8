#pragma once
/// \file Process memory figures from /proc/self (Linux): resident set, its peak, and resetting the peak.
namespace hw {

/// Current resident set size, MiB (0 if unknown).
double rss_mib();
/// Peak resident set size since start or the last reset_peak_rss(), MiB (0 if unknown).
double peak_rss_mib();
/// Resets the kernel's peak-RSS counter (VmHWM) to the current RSS; false if not supported.
bool reset_peak_rss();

}  // namespace hw
