#pragma once
// StopRequest: while one lives, the first SIGINT or SIGTERM does not kill the process but
// asks the lab test to stop at the end of its current step (it writes a checkpoint and
// returns; `demcrete run` exits with status 4, naming that first signal); the default actions
// of both come back at once, so a second one of either kills (a signal ignored when the
// process started stays ignored, as the background jobs of a script have SIGINT). SIGXFSZ is
// ignored meanwhile, so that a file size limit (ulimit -f) makes a write fail with an error rather
// than kill the process. The old dispositions come back when it goes.
#include <csignal>

namespace demcrete {

class StopRequest {
 public:
  explicit StopRequest(bool handleSignals = true);
  ~StopRequest();
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  bool requested() const;
  int signal() const;  // SIGINT or SIGTERM; 0 before any

 private:
  bool handling_;
  struct sigaction oldInt_ {
  }, oldTerm_{}, oldFileSize_{};
};

}  // namespace demcrete
