#pragma once
// The keyboard of a terminal as a joystick. Works on any terminal fd (the process passes
// STDIN_FILENO; tests pass a pseudo-terminal), which is in raw mode while the source lives.
//
//   w / s   forward / back          a / d   strafe left / right
//   q / e   turn left / right       space   stop (all axes released now)
//   k       kick                    p       pass
//   t       toggle training         x, Ctrl-C   quit
// Letters are case-insensitive. Other bytes, and escape sequences (arrow keys, function
// keys), are ignored and counted in rejected().
//
// A terminal sends no key-up events, only the auto-repeat of a held key. So a key holds its
// axis until it has not been seen for `release_after_ms`; before its first repeat the
// terminal's repeat delay (typically 250-660 ms) applies, hence the longer
// `first_release_after_ms`. The opposite key on the same axis takes over at once.

#include <array>
#include <chrono>
#include <cstdint>

#include "tacit/config.hpp"
#include "tacit/teleop/input_source.hpp"
#include "tacit/teleop/raw_terminal.hpp"

namespace tacit::teleop {

struct KeyboardParams {
  int release_after_ms = 300;        // a repeating key's axis drops this long after its last repeat
  int first_release_after_ms = 600;  // ... and this long after a press that has not repeated yet

  // Keys as above; missing keys keep their defaults, unknown keys are ConfigErrors.
  static KeyboardParams from_config(const ConfigNode& node);
};

class KeyboardSource final : public InputSource {
 public:
  using Clock = std::chrono::steady_clock;
  using NowFn = Clock::time_point (*)();

  // Puts `fd` (not owned) in raw mode. `now` is the clock key releases are timed by (tests
  // pass a fake one). Throws InputOpenError if `fd` is not a terminal.
  explicit KeyboardSource(int fd, KeyboardParams params = {}, NowFn now = &Clock::now);
  ~KeyboardSource() override = default;  // the RawTerminal member restores the terminal

  PollResult poll(std::chrono::milliseconds timeout) override;
  std::uint64_t rejected() const override { return ignored_; }

  // Restores the terminal now (e.g. before printing a report); polling still works, but
  // the terminal is back in line mode. For a signal handler use restore_raw_terminals().
  void restore_terminal() noexcept { terminal_.restore(); }
  const RawTerminal& terminal() const { return terminal_; }

 private:
  enum Axis { kForward = 0, kStrafe = 1, kTurn = 2, kAxes = 3 };
  enum class Escape : std::uint8_t { kNone, kAfterEsc, kCsi, kSs3 };
  struct HeldKey {
    int direction = 0;      // -1, 0, +1
    bool repeated = false;  // seen again since it was pressed
    Clock::time_point last_seen{};
  };

  void handle(unsigned char byte, Clock::time_point t);
  void press(Axis axis, int direction, Clock::time_point t);
  void fail(InputError error, int error_number);
  PollResult result(Clock::time_point now);

  int fd_;
  KeyboardParams params_;
  NowFn now_;
  RawTerminal terminal_;
  std::array<HeldKey, kAxes> held_{};
  Escape escape_ = Escape::kNone;
  SourceState state_;
  std::uint64_t ignored_ = 0;
};

}  // namespace tacit::teleop
