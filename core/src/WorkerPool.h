// Data-parallel loops for the restricted Delaunay update (paper 2.4's per-element
// oracle work) and the optimizer's plans (paper 2.5, one per vertex of a pass). Each
// index writes only its own result, so a loop's outcome does not depend on how many
// threads ran it: meshes are the same with 1 thread or many.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace isotet::detail {

class WorkerPool
{
public:
  /// `threads` <= 0: every core.
  explicit WorkerPool(int threads = 1);
  ~WorkerPool();
  WorkerPool(WorkerPool&&) noexcept;
  WorkerPool& operator=(WorkerPool&&) noexcept;
  int threads() const { return Threads; }

  /// f(i) for i in [0, n); in parallel when there is enough work to pay for it.
  void forEach(std::size_t n, const std::function<void(std::size_t)>& f) const;
  /// Whether forEach(n, ...) would use more than one thread.
  bool parallel(std::size_t n) const;
  /// f(i) for i in [0, n), for items that each cost tens of microseconds (an optimizer
  /// plan): in parallel from a few dozen items, in chunks of `grain`.
  void forEachHeavy(std::size_t n, const std::function<void(std::size_t)>& f, std::size_t grain = 2) const;

private:
  void run(std::size_t n, const std::function<void(std::size_t)>& f, bool inParallel, std::size_t grain) const;
  struct Arena;
  int Threads = 1;
  std::unique_ptr<Arena> Impl; ///< TBB's, kept out of the header (tests include it)
};

} // namespace isotet::detail
