// A persistent pool of worker threads (private to raster/): run() executes one task on every thread
// of the pool, the calling thread included, and returns when all have finished. Threads are created
// once; a run() is two semaphore hand-offs per worker and allocates nothing.
#pragma once

#include <atomic>
#include <memory>
#include <semaphore>
#include <thread>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::raster::detail {

class TileWorkerPool {
 public:
  /// A task: called once per thread with the thread's index (0 is the calling thread).
  using Task = void (*)(void* context, int thread_index);

  /// A pool of `threads` threads in total: the caller and threads − 1 workers.
  static Result<std::unique_ptr<TileWorkerPool>> create(int threads);
  /// Stops and joins the workers.
  ~TileWorkerPool();
  TileWorkerPool(const TileWorkerPool&) = delete;
  TileWorkerPool& operator=(const TileWorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs task(context, i) on every thread i; returns when every call has returned.
  void run(Task task, void* context);

 private:
  // One worker's wake-up signal, on its own cache line so waking one does not disturb another.
  struct alignas(64) Wake {
    std::binary_semaphore signal{0};
  };

  TileWorkerPool() = default;
  void worker_main(int index);

  std::vector<std::thread> workers_;
  std::unique_ptr<Wake[]> wake_;
  std::counting_semaphore<> done_{0};
  Task task_ = nullptr;
  void* context_ = nullptr;
  bool stopping_ = false;
};

}  // namespace gazelight::raster::detail
