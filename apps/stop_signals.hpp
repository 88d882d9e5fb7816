#pragma once
// Ctrl-C and SIGTERM during `lookout run` and `lookout sweep`: while a
// StopSignals lives, either signal only sets a flag, which the episodes read
// at every control step (EpisodeOptions::cancel) and answer by throwing
// scenarios::Cancelled; the command then removes what it had begun to write
// and exits 128 + the signal (130, 143).
//
// A second signal more than a second after the first ends the process at
// once. Sooner, it is the same request delivered twice: `timeout` and a
// cluster's job killer signal both the process and its process group.

#include <atomic>

namespace lookout::apps {

class StopSignals {
 public:
  // Clears the flag and installs the handlers; the destructor restores the
  // previous ones.
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The flag, for EpisodeOptions::cancel and SweepOptions::cancel.
  static const std::atomic<bool>* flag();
  // The exit code for a stop: 128 + the signal received (SIGINT if none).
  static int exitCode();
};

}  // namespace lookout::apps
