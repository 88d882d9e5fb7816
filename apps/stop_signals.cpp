#include "lookout/apps/stop_signals.hpp"

#include <signal.h>
#include <time.h>

namespace lookout::apps {

namespace {

// The handler may touch only lock-free atomics.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<long long> g_first_signal_ms{0};
static_assert(std::atomic<long long>::is_always_lock_free, "a signal handler may store only a lock-free atomic");

struct sigaction g_old_int {};
struct sigaction g_old_term {};

long long monotonicMilliseconds() {
  struct timespec now {};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  return static_cast<long long>(now.tv_sec) * 1000 + now.tv_nsec / 1000000;
}

extern "C" void onStopSignal(int signal) {
  const long long now = monotonicMilliseconds();
  if (g_stop.load() && now - g_first_signal_ms.load() > 1000) {
    ::signal(signal, SIG_DFL);  // both async-signal-safe
    ::raise(signal);
    return;
  }
  if (!g_stop.load()) g_first_signal_ms.store(now);
  g_signal.store(signal);
  g_stop.store(true);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop = false;
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  action.sa_flags = SA_RESTART;  // no EINTR in the workers' writes
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>* StopSignals::flag() { return &g_stop; }

int StopSignals::exitCode() { return 128 + (g_signal.load() != 0 ? g_signal.load() : SIGINT); }

}  // namespace lookout::apps
