#pragma once
// SIGINT / SIGTERM as a stop request, for the example programs that run long relaxations.
//
// A signal handler may only set a flag, so a watcher thread polls it (every 50 ms) and turns it
// into std::stop_source::request_stop(); turgor::relax() checks the stop token between steps
// and returns with `interrupted` set. The first signal also restores the default handlers, so
// a second one ends the program at once. One SignalStop per program.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <stop_token>
#include <thread>

namespace turgor_examples {

namespace detail {
inline std::atomic<int> received_signal{0};
extern "C" inline void record_signal(int s) {
  received_signal.store(s);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
}  // namespace detail

class SignalStop {
 public:
  /// Installs the handlers; `program` names the message printed when a signal arrives.
  explicit SignalStop(const char* program) {
    std::signal(SIGINT, detail::record_signal);
    std::signal(SIGTERM, detail::record_signal);
    watcher_ = std::jthread([this, program](std::stop_token done) {
      while (!done.stop_requested()) {
        if (const int s = detail::received_signal.load(); s != 0) {
          std::fprintf(stderr, "%s: signal %d: stopping after this step\n", program, s);
          source_.request_stop();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;
  ~SignalStop() { watcher_.request_stop(); }

  /// The stop source to hand to the relaxations.
  [[nodiscard]] std::stop_source& source() noexcept { return source_; }

 private:
  std::stop_source source_;
  std::jthread watcher_;  // declared last: joined before source_ goes away
};

}  // namespace turgor_examples
