// SIGINT and SIGTERM ask a simulating command to stop at the end of its current step and save
// what it can. The handler only records which signal came (async-signal-safe); the time loops
// poll it.
#pragma once

namespace rodbed::app {

// Installs the handler for SIGINT and SIGTERM.
void install_stop_handlers();

// The signal that asked to stop, or 0 while none came.
[[nodiscard]] int stop_signal();

// "SIGINT", "SIGTERM" (or "signal N").
[[nodiscard]] const char* signal_name(int signal);

// What a shell reports for a process ended by SIGNAL: 128 + SIGNAL (130 SIGINT, 143 SIGTERM).
[[nodiscard]] int exit_code_for_signal(int signal);

}  // namespace rodbed::app
