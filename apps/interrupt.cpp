#include "interrupt.hpp"

namespace ballast::apps {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void onSignal(int signal) {
  if (received != 0) {
    std::signal(signal, SIG_DFL);  // the second time: the user means it
    std::raise(signal);
    return;
  }
  received = signal;
}

}  // namespace

void installInterruptHandlers() {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

const volatile std::sig_atomic_t* interruptFlag() { return &received; }

std::string signalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace ballast::apps
