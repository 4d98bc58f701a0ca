// Rows of a form-factor matrix spread over std::threads. Rows are handed out one at a time from a
// shared counter, because they differ in cost; each row is computed by exactly one thread into
// memory only that row owns, so the result is the same whatever the thread count.
// Shared by every method that fills a matrix row by row (hemicube, ray casting, exact).
#pragma once

#include <functional>

namespace radbake::formfactor {

// 0 → std::thread::hardware_concurrency() (at least 1); otherwise `requested`.
int resolve_threads(int requested);

// Runs row(i) for every i in [0, count) on min(threads, count) threads, the calling thread among
// them. make_row runs once on each thread and returns that thread's row function, so per-thread
// buffers live in its closure. `progress`, if set, gets the done fraction after each row,
// serialised and non-decreasing, ending at 1: rows weigh row_weight(i) each (1 when it is empty).
// The first exception thrown by a row stops the handing out of rows and is rethrown here.
void for_each_row(int count, int threads, const std::function<void(double)>& progress,
                  const std::function<std::function<void(int)>()>& make_row, const std::function<double(int)>& row_weight = {});

}  // namespace radbake::formfactor
