// Work items first..last-1 on a pool of threads, their results handed on in index order as soon
// as each and every item before it is done: what a batch or a campaign writes is the same for any
// thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadsmc::sim {

/// work(i) runs on any thread; done(result) is called one at a time, in order of i.
/// threads = 0: every core.
template <class Work, class Done>
void ordered_parallel_for(std::int64_t first, std::int64_t last, unsigned threads, Work&& work, Done&& done) {
  using Result = std::decay_t<decltype(work(first))>;
  std::atomic<std::int64_t> next{first};
  std::mutex order;
  std::map<std::int64_t, Result> waiting;  // done, but an item before them is not
  std::int64_t next_to_hand = first;
  const auto worker = [&] {
    for (;;) {
      const std::int64_t i = next.fetch_add(1);
      if (i >= last) return;
      Result result = work(i);
      const std::lock_guard<std::mutex> lock(order);
      waiting.emplace(i, std::move(result));
      for (auto it = waiting.begin(); it != waiting.end() && it->first == next_to_hand; it = waiting.erase(it)) {
        done(std::move(it->second));
        ++next_to_hand;
      }
    }
  };
  unsigned pool_size = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  pool_size = static_cast<unsigned>(std::min<std::int64_t>(pool_size, std::max<std::int64_t>(last - first, 1)));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < pool_size; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

/// The same over blocks of up to `block` consecutive items: work(begin, end) on items
/// begin..end-1 (the batch engine's packets of flights).
template <class Work, class Done>
void ordered_parallel_for_blocks(std::int64_t first, std::int64_t last, std::int64_t block, unsigned threads,
                                 Work&& work, Done&& done) {
  ordered_parallel_for(
      std::int64_t(0), (last - first + block - 1) / block, threads,
      [&](std::int64_t b) { return work(first + b * block, std::min(last, first + (b + 1) * block)); }, done);
}

}  // namespace quadsmc::sim
