#include "framework/thread_busy.hpp"

#include <algorithm>
#include <chrono>

namespace tlsph {

ThreadBusy::ThreadBusy(int threads) : slots_(static_cast<std::size_t>(std::max(threads, 1))) {}

ThreadBusy::Scope::Scope(ThreadBusy& busy)
    : busy_(busy), thread_(omp_get_thread_num()), start_(SectionTimer::Clock::now()) {}

ThreadBusy::Scope::~Scope() {
  // A team larger than the one sized for (omp_set_num_threads raised later) is not timed.
  if (thread_ < static_cast<int>(busy_.slots_.size()))
    busy_.slots_[thread_].seconds +=
        std::chrono::duration<double>(SectionTimer::Clock::now() - start_).count();
}

std::vector<double> ThreadBusy::seconds() const {
  std::size_t used = 0;
  for (std::size_t t = 0; t < slots_.size(); ++t)
    if (slots_[t].seconds > 0.0) used = t + 1;
  std::vector<double> s(used);
  for (std::size_t t = 0; t < used; ++t) s[t] = slots_[t].seconds;
  return s;
}

nlohmann::json ThreadBusy::summary() const {
  const std::vector<double> s = seconds();
  double sum = 0.0, most = 0.0;
  for (double x : s) sum += x, most = std::max(most, x);
  const double imbalance = s.size() > 1 && sum > 0.0 ? most / (sum / s.size()) - 1.0 : 0.0;
  return {{"busy_s", s}, {"imbalance", imbalance}};
}

}  // namespace tlsph
