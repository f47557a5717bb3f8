#include "src/app/bench_memory.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace hw {
namespace {

double status_kib(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while (std::getline(in, line)) {
    if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':') return std::stod(line.substr(n + 1));
  }
  return 0.0;
}

}  // namespace

double rss_mib() { return status_kib("VmRSS") / 1024.0; }

double peak_rss_mib() { return status_kib("VmHWM") / 1024.0; }

bool reset_peak_rss() {
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return false;
  const bool ok = std::fputs("5", f) >= 0;
  return std::fclose(f) == 0 && ok;
}

}  // namespace hw
