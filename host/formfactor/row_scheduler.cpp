#include "formfactor/row_scheduler.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace radbake::formfactor {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void for_each_row(int count, int threads, const std::function<void(double)>& progress,
                  const std::function<std::function<void(int)>()>& make_row, const std::function<double(int)>& row_weight) {
  if (count <= 0) {
    if (progress) progress(1.0);
    return;
  }
  double total = 0.0;
  if (progress)
    for (int i = 0; i < count; ++i) total += row_weight ? row_weight(i) : 1.0;
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex report;  // guards done, rows_done, first_error and the progress callback
  double done = 0.0;
  int rows_done = 0;
  std::exception_ptr first_error;

  auto work = [&] {
    try {
      const std::function<void(int)> row = make_row();
      for (int i = next.fetch_add(1); i < count && !failed.load(); i = next.fetch_add(1)) {
        row(i);
        if (!progress) continue;
        const std::lock_guard lock(report);
        done += row_weight ? row_weight(i) : 1.0;
        // The last row reports exactly 1, whatever the rounding of the sum.
        progress(++rows_done == count || total <= 0.0 ? 1.0 : std::min(1.0, done / total));
      }
    } catch (...) {
      const std::lock_guard lock(report);
      if (!first_error) first_error = std::current_exception();
      failed.store(true);
    }
  };

  const int n = std::min(std::max(1, threads), count);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(n - 1));
  try {
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
  } catch (...) {  // no thread to be had: stop the ones started before leaving
    failed.store(true);
    for (std::thread& t : pool) t.join();
    throw;
  }
  work();  // the calling thread is one of the workers
  for (std::thread& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace radbake::formfactor
