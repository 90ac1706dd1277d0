#pragma once
// A terminal in raw input mode for as long as a RawTerminal lives, restored on every exit
// path we can reach:
//  * scope exit, exceptions included: the destructor;
//  * exit() and returning from main: an atexit hook installed by the first RawTerminal;
//  * a signal: SIGINT/SIGTERM/SIGHUP ask the process to shut down (contract::
//    install_shutdown_handler), so the destructor runs; a second such signal ends it at once
//    after restore_raw_terminals() (the last-resort hook tacit-teleop sets; it is
//    async-signal-safe). In raw mode Ctrl-C is not a signal but an ordinary byte (the keyboard
//    source reads it as "quit"), so this path matters for `kill -INT`, SIGTERM from a launcher,
//    SIGHUP.
// SIGKILL cannot be caught; `stty sane` repairs the terminal then.
//
// Only input processing is made raw (no line buffering, echo, signal keys, flow control or
// CR/NL translation). Output processing stays on, so log lines still start at column 0.

#include <termios.h>

namespace tacit::teleop {

class RawTerminal {
 public:
  // Saves `fd`'s settings and switches it to raw input. Throws InputOpenError if `fd` is
  // not a terminal, cannot be configured, or too many terminals are raw at once (8).
  explicit RawTerminal(int fd);
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

  // Puts the saved settings back now; later calls (and the destructor) do nothing more.
  void restore() noexcept;
  bool active() const { return slot_ >= 0; }
  int fd() const { return fd_; }
  const termios& saved() const { return saved_; }

 private:
  int fd_;
  int slot_ = -1;  // index in the process-wide registry the signal path walks
  termios saved_{};
};

// Async-signal-safe: puts back the saved settings of every terminal a live RawTerminal has
// made raw. Uses only atomics and tcsetattr(3). Idempotent; the RawTerminals stay valid
// (their destructors restore once more, harmlessly).
void restore_raw_terminals() noexcept;

}  // namespace tacit::teleop
