#include "safepath/core/progress.hpp"

#include <cstdio>
#include <iostream>

namespace safepath::core {

std::string format_duration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, (static_cast<int>(s) / 60) % 60);
  return buf;
}

Progress::Progress(std::string task, int total)
    : task_(std::move(task)), total_(total), start_(std::chrono::steady_clock::now()) {}

void Progress::finished(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  ++timed_;
  print(what, "done");
}

void Progress::skipped(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  print(what, "already done");
}

void Progress::note(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  print(what, "...");
}

void Progress::print(const std::string& what, const char* verb) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string eta = "?";
  if (timed_ > 0) eta = format_duration(elapsed / timed_ * (total_ - done_));
  std::cerr << "[" << task_ << " " << done_ << "/" << total_ << "] " << what << " " << verb << "  elapsed "
            << format_duration(elapsed) << "  eta " << eta << std::endl;
}

}  // namespace safepath::core
