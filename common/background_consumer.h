#pragma once
// Hands items to one background thread that consumes them in the order they were pushed, so that the
// producing thread can go on producing: `generate` simulates and renders frame k+1 on its own thread
// (the OpenGL context is bound to it) while frame k is encoded, hashed and written on the second core.
//
// At most `capacity` items wait; Push blocks when that many are queued, so memory stays bounded when
// the consumer is the slower side. The first exception the consumer throws is kept and rethrown in the
// producer by the next Push or by Finish; the items still queued after it are dropped, not consumed.
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <optional>
#include <thread>
#include <utility>

#include <tbb/concurrent_queue.h>

namespace softbench {

template <typename T>
class BackgroundConsumer {
 public:
  BackgroundConsumer(std::function<void(T&)> consume, std::ptrdiff_t capacity) : consume_(std::move(consume)) {
    queue_.set_capacity(capacity);
    thread_ = std::thread([this] { Run(); });
  }

  // Without Finish (the producer failed): the queued items are dropped and the thread joined.
  ~BackgroundConsumer() {
    if (!thread_.joinable()) return;
    dropping_ = true;
    queue_.push(std::nullopt);
    thread_.join();
  }

  BackgroundConsumer(const BackgroundConsumer&) = delete;
  BackgroundConsumer& operator=(const BackgroundConsumer&) = delete;

  // Queues one item (blocks while `capacity` items wait); rethrows the consumer's first error.
  void Push(T item) {
    RethrowIfFailed();
    queue_.push(std::optional<T>(std::move(item)));
  }

  // Waits until every pushed item is consumed and the thread has ended; rethrows the consumer's first
  // error. Push may not follow it.
  void Finish() {
    if (thread_.joinable()) {
      queue_.push(std::nullopt);
      thread_.join();
    }
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void Run() {
    std::optional<T> item;
    for (;;) {
      queue_.pop(item);
      if (!item) return;
      // After an error the producer learns of it at its next Push; until then items are drained, not
      // consumed, so that a Push never blocks on a full queue that nobody empties.
      if (failed_ || dropping_) continue;
      try {
        consume_(*item);
      } catch (...) {
        error_ = std::current_exception();
        failed_ = true;
      }
    }
  }

  void RethrowIfFailed() {
    if (!failed_) return;
    Finish();  // ends the thread, then rethrows error_
  }

  std::function<void(T&)> consume_;
  tbb::concurrent_bounded_queue<std::optional<T>> queue_;
  std::exception_ptr error_;  // written by the thread before failed_ is set
  std::atomic<bool> failed_{false};
  std::atomic<bool> dropping_{false};
  std::thread thread_;  // last: starts after the members it uses exist
};

}  // namespace softbench
