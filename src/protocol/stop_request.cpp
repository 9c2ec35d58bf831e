#include "protocol/stop_request.hpp"

#include <utility>

namespace demcrete {

namespace {

volatile std::sig_atomic_t caught = 0;

// the first signal is kept, and both get their default action back at once, so that a second
// one of either kills (sigaction is async-signal-safe)
extern "C" void noteStop(int signal) {
  if (caught == 0) caught = signal;
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  for (int s : {SIGINT, SIGTERM}) {
    struct sigaction now {};
    // one ignored when the process started stays ignored
    if (sigaction(s, nullptr, &now) == 0 && now.sa_handler == noteStop)
      sigaction(s, &fallback, nullptr);
  }
}

}  // namespace

StopRequest::StopRequest(bool handleSignals) : handling_(handleSignals) {
  caught = 0;
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, &oldFileSize_);
  if (!handling_) return;
  // noteStop brings the default actions back for the next one; a signal ignored when the
  // process started (a background job of a script) stays ignored
  struct sigaction note {};
  note.sa_handler = noteStop;
  sigemptyset(&note.sa_mask);
  // the other one waits while it runs, then meets the default action
  sigaddset(&note.sa_mask, SIGINT);
  sigaddset(&note.sa_mask, SIGTERM);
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
