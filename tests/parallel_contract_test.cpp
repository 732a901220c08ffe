// The contract of whet::parallel_for (kernel/parallel.h) on both of its back-ends: TBB in
// the normal builds and std::thread under ThreadSanitizer (scripts/run_tests.sh tsan runs
// these "parallel: ..." cases there). Every index is visited exactly once, by at most
// `threads` threads at a time, the loop bodies see what the caller wrote before the loop, and an
// exception thrown by a body reaches the caller after every worker has stopped.
#include <doctest/doctest.h>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "kernel/parallel.h"

using namespace whet;

TEST_CASE("parallel: parallel_for visits every index exactly once for any size, grain and thread count") {
  for (const std::size_t n : {std::size_t{1}, std::size_t{63}, std::size_t{64}, std::size_t{65},
                              std::size_t{1000}, std::size_t{4097}}) {
    for (const std::size_t grain : {std::size_t{1}, std::size_t{7}, std::size_t{64}}) {
      for (const int threads : {1, 2, 3, 8}) {
        // Written by the caller before the loop and read in the bodies.
        std::vector<int> input(n);
        for (std::size_t i = 0; i < n; ++i) input[i] = int(i) * 3;
        std::vector<int> visits(n, 0);
        std::vector<int> copy(n, -1);
        std::atomic<int> bad_ranges{0}, active{0}, most_active{0};
        parallel_for(
            n, threads,
            [&](std::size_t b, std::size_t e) {
              const int now = ++active;
              int seen = most_active.load();
              while (now > seen && !most_active.compare_exchange_weak(seen, now)) {
              }
              if (b >= e || e > n) {
                ++bad_ranges;
              } else {
                for (std::size_t i = b; i < e; ++i) {
                  ++visits[i];
                  copy[i] = input[i];
                }
              }
              --active;
            },
            grain);
        CAPTURE(n);
        CAPTURE(grain);
        CAPTURE(threads);
        REQUIRE(bad_ranges.load() == 0);
        for (std::size_t i = 0; i < n; ++i) {
          REQUIRE(visits[i] == 1);
          REQUIRE(copy[i] == input[i]);
        }
        CHECK(most_active.load() >= 1);
        CHECK(most_active.load() <= threads);
      }
    }
  }
}

TEST_CASE("parallel: an exception thrown by a loop body reaches the caller") {
  for (const int threads : {1, 2, 4}) {
    std::atomic<int> calls{0};
    CHECK_THROWS_AS(parallel_for(
                        10000, threads,
                        [&](std::size_t, std::size_t e) {
                          ++calls;
                          if (e > 5000) throw std::runtime_error("body failed");  // every range past index 5000
                        },
                        10),
                    std::runtime_error);
    CHECK(calls.load() >= 1);
    // The pool is usable again afterwards.
    std::vector<int> out(100, 0);
    parallel_for(100, threads, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) out[i] = 1;
    }, 1);
    for (const int v : out) CHECK(v == 1);
  }
}

TEST_CASE("parallel: parallel_reduce_ordered gives the same sum for every thread count") {
  std::vector<double> values(5000);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 1.0 / double(i + 1);
  auto sum = [&](int threads) {
    return parallel_reduce_ordered(
        values.size(), threads, 0.0,
        [&](std::size_t b, std::size_t e) {
          double s = 0;
          for (std::size_t i = b; i < e; ++i) s += values[i];
          return s;
        },
        [](double a, double b) { return a + b; }, 97);
  };
  const double one = sum(1);
  for (const int threads : {2, 3, 8}) CHECK(sum(threads) == one);
}
