#pragma once
// One small deterministic parallel-for / reduce over TBB (libtbb-dev).
//
// Determinism rules the callers follow (docs/performance.md): every item writes its
// own output slot (by index), and reductions go through parallel_reduce_ordered(), whose
// blocks are fixed by `block` alone (never by the thread count) and combined left to
// right. So a result is the same bit for bit for any number of threads, including 1.
//
// Under ThreadSanitizer (scripts/run_tests.sh tsan) the loops run on std::thread instead
// of TBB: Debian's libtbb is not built with TSan, so the hand-over of a loop to TBB's
// workers (its own atomics and futexes) is invisible to TSan, which then reports false
// races both inside TBB's headers and in whetstone's loop bodies (a body reading what the
// caller wrote before the loop). pthread_create/join are seen, so every report left is
// one in whetstone's code. Same contract: every index once, at most `threads` threads,
// the caller works too, exceptions propagate (docs/hardening.md).
#if defined(__SANITIZE_THREAD__)
#define WHET_PARALLEL_STD_THREADS 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define WHET_PARALLEL_STD_THREADS 1
#endif
#endif

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>
#ifdef WHET_PARALLEL_STD_THREADS
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#endif

namespace whet {

/// Threads to use for a request: `threads` when > 0, else every core TBB sees
/// (tbb::info::default_concurrency(), which honours the process affinity mask).
inline int resolve_thread_count(int threads) {
  if (threads > 0) return threads;
  return std::max(1, tbb::info::default_concurrency());
}

/// Calls fn(begin, end) on sub-ranges covering [0, n) exactly once, from at most
/// `threads` threads (0 = all cores; 1 = inline on the calling thread, no TBB).
/// Ranges hold at least ~`grain` items. fn must only write per-index outputs (or its own
/// thread-local scratch); exceptions thrown by fn propagate to the caller.
template <class Fn>
void parallel_for(std::size_t n, int threads, Fn&& fn, std::size_t grain = 64) {
  if (n == 0) return;
  const int t = resolve_thread_count(threads);
  grain = std::max<std::size_t>(1, grain);
  if (t <= 1 || n <= grain) {
    fn(std::size_t{0}, n);
    return;
  }
#ifdef WHET_PARALLEL_STD_THREADS
  // Chunks of `grain` items handed out in order by an atomic counter; the first
  // exception stops the hand-out and is rethrown after every thread has joined.
  const std::size_t chunks = (n + grain - 1) / grain;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (std::size_t c = next++; c < chunks && !failed; c = next++) {
      try {
        fn(c * grain, std::min(n, (c + 1) * grain));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t helpers = std::min<std::size_t>(std::size_t(t), chunks) - 1;
  try {
    for (std::size_t i = 0; i < helpers; ++i) pool.emplace_back(work);
  } catch (...) {  // no thread could be started: stop the others, then rethrow
    failed = true;
    for (auto& th : pool) th.join();
    throw;
  }
  work();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
#else
  tbb::task_arena arena(t);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { fn(r.begin(), r.end()); });
  });
#endif
}

/// Deterministic reduction: [0, n) is cut into fixed blocks of `block` items (the cut
/// depends on n and block only); map(begin, end) -> T is evaluated per block in parallel,
/// and the partial results are folded left to right: combine(combine(init, p0), p1)...
/// The result is therefore independent of `threads` bit for bit.
template <class T, class Map, class Combine>
T parallel_reduce_ordered(std::size_t n, int threads, T init, Map&& map, Combine&& combine,
                          std::size_t block = 1024) {
  if (n == 0) return init;
  block = std::max<std::size_t>(1, block);
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<T> partial(blocks, init);
  parallel_for(
      blocks, threads,
      [&](std::size_t b0, std::size_t b1) {
        for (std::size_t b = b0; b < b1; ++b)
          partial[b] = map(b * block, std::min(n, (b + 1) * block));
      },
      1);
  T acc = std::move(init);
  for (auto& p : partial) acc = combine(std::move(acc), std::move(p));
  return acc;
}

}  // namespace whet
