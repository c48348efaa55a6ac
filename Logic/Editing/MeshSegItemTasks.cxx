#include "MeshSegItemTasks.h"

#include "MeshSegErrors.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <vector>

namespace meshseg {

void RunItemTasks(size_t count, int threads, const std::function<void()>& progress,
                  const std::function<void(size_t, const std::atomic<bool>&)>& task)
{
  // One task per item; workers take the next item until none is left.
  const int workers = std::max(1, std::min<int>(static_cast<int>(count),
                                                threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<std::exception_ptr> errors(count);
  std::atomic<size_t> next{ 0 };
  std::atomic<int> running{ workers };
  std::atomic<bool> cancel{ false };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (size_t i = next++; i < count && !cancel; i = next++)
        try
        {
          task(i, cancel);
        }
        catch (...)
        {
          errors[i] = std::current_exception();
          cancel = true; // one failure fails them all: stop the others
        }
      --running;
    });
  // Progress at once, then every 20 ms while the items run: the caller hears of the work at least
  // once, however fast the items are (a Cancel from it must not depend on the items' speed).
  std::exception_ptr stopped;
  for (bool first = true; first || running > 0; first = false)
  {
    if (!first)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!stopped)
      try
      {
        progress();
      }
      catch (...)
      {
        stopped = std::current_exception();
        cancel = true;
      }
  }
  for (std::thread& t : pool)
    t.join();
  if (stopped)
    std::rethrow_exception(stopped);
  // The failure that stopped the others, not the Cancel they then saw.
  std::exception_ptr cancelled;
  for (const std::exception_ptr& error : errors)
    if (error)
      try
      {
        std::rethrow_exception(error);
      }
      catch (const OperationCancelled&)
      {
        cancelled = error;
      }
  if (cancelled)
    std::rethrow_exception(cancelled);
}

} // namespace meshseg
