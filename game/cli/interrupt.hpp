#pragma once
// Ctrl-C (SIGINT) and SIGTERM for long headless runs: the handler only sets a flag (an
// async-signal-safe std::atomic<int>); the run's loop checks it once a frame, stops, writes what
// it has marked "interrupted": true and exits non-zero (128 + the signal, the shell's habit).
// Installed by the modes, never by the engine or the runtime (they know no command line).
// SDL installs its own SIGINT/SIGTERM handlers when its event loop starts (unless
// SDL_HINT_NO_SIGNAL_HANDLERS), so install these after the game (and its GL context) exists.

namespace rubble::cli {

// Installs the handlers (SA_RESETHAND: a second Ctrl-C kills at once, as it would without us).
void install_interrupt_handlers();
// The signal that asked the run to stop, or 0.
int interrupt_signal();
inline bool interrupted() { return interrupt_signal() != 0; }
// The exit status of an interrupted run: 128 + the signal.
inline int interrupted_exit_code() { return 128 + interrupt_signal(); }

}  // namespace rubble::cli
