#include "compiler/parallel.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace shadetree {

void forEachOnEveryCore(size_t count, const std::function<void(size_t)>& work) {
    std::atomic<size_t> next{0};
    auto run = [&] {
        for (size_t k; (k = next++) < count;) work(k);
    };
    const size_t threads = std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), count);
    std::vector<std::thread> helpers;
    for (size_t t = 1; t < threads; ++t) helpers.emplace_back(run);
    run();
    for (std::thread& t : helpers) t.join();
}

}  // namespace shadetree
