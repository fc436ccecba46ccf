#include "WorkerPool.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace isotet::detail {

namespace {
/// Below this many items (an optimizer move's star) threads cost more than they save.
constexpr std::size_t MinParallelItems = 256;
constexpr std::size_t Grain = 32;
/// The same for items of tens of microseconds each.
constexpr std::size_t MinParallelHeavyItems = 32;
} // namespace

struct WorkerPool::Arena
{
  explicit Arena(int threads)
    : arena(threads)
  {
  }
  tbb::task_arena arena;
};

WorkerPool::WorkerPool(int threads)
{
  Threads = threads > 0 ? threads : tbb::this_task_arena::max_concurrency();
  if (Threads > 1)
    Impl = std::make_unique<Arena>(Threads);
}

WorkerPool::~WorkerPool() = default;
WorkerPool::WorkerPool(WorkerPool&&) noexcept = default;
WorkerPool& WorkerPool::operator=(WorkerPool&&) noexcept = default;

bool WorkerPool::parallel(std::size_t n) const { return Impl && n >= MinParallelItems; }

void WorkerPool::forEach(std::size_t n, const std::function<void(std::size_t)>& f) const
{
  run(n, f, parallel(n), Grain);
}

void WorkerPool::forEachHeavy(std::size_t n, const std::function<void(std::size_t)>& f, std::size_t grain) const
{
  run(n, f, Impl && n >= MinParallelHeavyItems, grain);
}

void WorkerPool::run(std::size_t n, const std::function<void(std::size_t)>& f, bool inParallel,
                     std::size_t grain) const
{
  if (!inParallel)
  {
    for (std::size_t i = 0; i < n; ++i)
      f(i);
    return;
  }
  Impl->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
        f(i);
    });
  });
}

} // namespace isotet::detail
