// SIGINT and SIGTERM during a run: the first one sets a flag that the step loop polls after each step
// (it then writes a checkpoint and stops cleanly, leaving every output valid); a second one ends the
// process at once with the default action.
#pragma once

#include <csignal>
#include <string>

namespace ballast::apps {

void installInterruptHandlers();
// 0 until a signal arrived, then its number. Points at a volatile sig_atomic_t (RunControl::interrupt).
const volatile std::sig_atomic_t* interruptFlag();
// "SIGINT", "SIGTERM" or "signal N".
std::string signalName(int signal);

}  // namespace ballast::apps
