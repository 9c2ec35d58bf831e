#include "protocol/stop_request.hpp"

namespace demcrete {

namespace {

volatile std::sig_atomic_t caught = 0;

extern "C" void noteStop(int signal) { caught = signal; }

}  // namespace

StopRequest::StopRequest(bool handleSignals) : handling_(handleSignals) {
  caught = 0;
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, &oldFileSize_);
  if (!handling_) return;
  // SA_RESETHAND: the default action is back for the next one
  struct sigaction note {};
  note.sa_handler = noteStop;
  note.sa_flags = SA_RESETHAND;
  sigemptyset(&note.sa_mask);
  sigaction(SIGINT, &note, &oldInt_);
  sigaction(SIGTERM, &note, &oldTerm_);
}

StopRequest::~StopRequest() {
  sigaction(SIGXFSZ, &oldFileSize_, nullptr);
  if (!handling_) return;
  sigaction(SIGINT, &oldInt_, nullptr);
  sigaction(SIGTERM, &oldTerm_, nullptr);
}

bool StopRequest::requested() const { return caught != 0; }
int StopRequest::signal() const { return caught; }

}  // namespace demcrete
