#pragma once
/// \file
/// What every benchmark in bench/ needs: a wall clock, the command-line options `--name value`
/// and `--flag`, and the process's peak resident memory. Header only (bench/ has no library).
#include <chrono>
#include <fstream>
#include <string>

namespace stiffx::bench {

using Clock = std::chrono::steady_clock;

/// Seconds since `t0`.
inline double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The value after `name` on the command line, or `def`.
inline std::string arg(int argc, char** argv, const std::string& name, const std::string& def) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  return def;
}

/// Whether `name` is on the command line.
inline bool flag(int argc, char** argv, const std::string& name) {
  for (int i = 1; i < argc; ++i)
    if (argv[i] == name) return true;
  return false;
}

/// Peak resident memory of this process [MiB] (VmHWM of /proc/self/status; 0 if unreadable).
inline double vm_hwm_mib() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb;
      in >> kb;
      return kb / 1024.0;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return 0;
}

}  // namespace stiffx::bench
