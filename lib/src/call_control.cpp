#include "mintime/call_control.hpp"

namespace mintime {
namespace {

CallControl*& current() {
  thread_local CallControl* control = nullptr;
  return control;
}

}  // namespace

void CallControl::report(std::size_t done, std::size_t total) {
  done_.store(done, std::memory_order_relaxed);
  total_.store(total, std::memory_order_relaxed);
  updates_.fetch_add(1, std::memory_order_release);
}

void CallControl::report_iteration(std::size_t iteration, std::size_t limit) {
  iterations_.store(iteration, std::memory_order_relaxed);
  limit_.store(limit, std::memory_order_relaxed);
  updates_.fetch_add(1, std::memory_order_release);
}

CallProgress CallControl::progress() const {
  CallProgress p;
  p.updates = updates_.load(std::memory_order_acquire);
  p.done = done_.load(std::memory_order_relaxed);
  p.total = total_.load(std::memory_order_relaxed);
  p.iterations = iterations_.load(std::memory_order_relaxed);
  p.iteration_limit = limit_.load(std::memory_order_relaxed);
  return p;
}

CallScope::CallScope(CallControl* control) : previous_(current()) { current() = control; }

CallScope::~CallScope() { current() = previous_; }

CallControl* current_call() { return current(); }

bool interrupt_requested() {
  const CallControl* c = current();
  return c != nullptr && c->interrupt_requested();
}

void throw_if_interrupted() {
  if (interrupt_requested()) throw Interrupted();
}

void report_progress(std::size_t done, std::size_t total) {
  if (CallControl* c = current()) c->report(done, total);
}

void report_iteration(std::size_t iteration, std::size_t limit) {
  if (CallControl* c = current()) c->report_iteration(iteration, limit);
}

}  // namespace mintime
