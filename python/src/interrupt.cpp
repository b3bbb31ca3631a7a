#include "interrupt.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace screwik::python {

namespace py = pybind11;

namespace {

// How long a pending signal may wait: short beside a person's patience, long beside the cost of
// taking the GIL.
constexpr std::chrono::milliseconds kSignalCheckInterval{50};

}  // namespace

void run_interruptible(std::stop_source& stop, const std::function<void()>& work) {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    done = true;
    finished.notify_one();
  });
  const auto wait = [&](std::optional<std::chrono::milliseconds> at_most) {
    const py::gil_scoped_release release;
    std::unique_lock lock(mutex);
    if (at_most) return finished.wait_for(lock, *at_most, [&] { return done; });
    finished.wait(lock, [&] { return done; });
    return true;
  };
  std::optional<py::error_already_set> interrupt;
  while (!wait(kSignalCheckInterval)) {
    if (PyErr_CheckSignals() != 0) {
      interrupt.emplace();  // takes the handler's exception
      stop.request_stop();
      wait(std::nullopt);
      break;
    }
  }
  worker.join();
  if (interrupt) throw std::move(*interrupt);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace screwik::python
