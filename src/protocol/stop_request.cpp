#include "protocol/stop_request.hpp"

#include <utility>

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
  // SA_RESETHAND: the default action is back for the next one; a signal ignored when the
  // process started (a background job of a script) stays ignored
  struct sigaction note {};
  note.sa_handler = noteStop;
  note.sa_flags = SA_RESETHAND;
  sigemptyset(&note.sa_mask);
  for (auto [signal, old] : {std::pair{SIGINT, &oldInt_}, std::pair{SIGTERM, &oldTerm_}}) {
    sigaction(signal, nullptr, old);
    if (old->sa_handler != SIG_IGN) sigaction(signal, &note, nullptr);
  }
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
