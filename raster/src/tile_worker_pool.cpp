#include "tile_worker_pool.hpp"

#include <string>
#include <system_error>

namespace gazelight::raster::detail {

Result<std::unique_ptr<TileWorkerPool>> TileWorkerPool::create(int threads) {
  if (threads < 1) return Error{"tile worker pool: " + std::to_string(threads) + " threads; at least 1"};
  std::unique_ptr<TileWorkerPool> pool(new TileWorkerPool());
  const auto workers = static_cast<size_t>(threads - 1);
  pool->wake_ = std::make_unique<Wake[]>(workers);
  pool->workers_.reserve(workers);
  for (size_t i = 0; i < workers; ++i) {
    try {
      pool->workers_.emplace_back([p = pool.get(), i] { p->worker_main(static_cast<int>(i) + 1); });
    } catch (const std::system_error& e) {
      // The destructor stops the workers started so far.
      return Error{"tile worker pool: cannot start worker thread " + std::to_string(i + 1) + " of " +
                   std::to_string(workers) + ": " + e.what()};
    }
  }
  return pool;
}

TileWorkerPool::~TileWorkerPool() {
  stopping_ = true;
  for (size_t i = 0; i < workers_.size(); ++i) wake_[i].signal.release();
  for (std::thread& worker : workers_) worker.join();
}

void TileWorkerPool::worker_main(int index) {
  Wake& wake = wake_[static_cast<size_t>(index - 1)];
  for (;;) {
    wake.signal.acquire();  // orders the caller's writes (task, context, the job) before our reads
    if (stopping_) return;
    task_(context_, index);
    done_.release();  // orders our writes before the caller's return from run()
  }
}

void TileWorkerPool::run(Task task, void* context) {
  task_ = task;
  context_ = context;
  for (size_t i = 0; i < workers_.size(); ++i) wake_[i].signal.release();
  task(context, 0);
  for (size_t i = 0; i < workers_.size(); ++i) done_.acquire();
}

}  // namespace gazelight::raster::detail
