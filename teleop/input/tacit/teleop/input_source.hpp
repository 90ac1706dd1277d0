#pragma once
// What a person at the controls asks for, and the narrow interface every input device
// (joystick, keyboard; the scripted demonstrator is separate) sits behind. DDS-free: the
// teleop process turns an OperatorCommand into a TeleopCommand sample.
//
// Polling is the per-tick path: no exceptions, no allocation; errors come back as values.
// Opening a device is not: constructors throw InputOpenError, which the process shell
// prints as one line before exiting with kExitBadInput.

#include <chrono>
#include <cstdint>
#include <stdexcept>

namespace tacit::teleop {

// Same numbers as ACTION_* in idl/tacit_msgs.idl and the training log's `action` column.
enum class Action : std::uint8_t { kNone = 0, kKick = 1, kPass = 2 };

struct OperatorCommand {
  double forward = 0;  // [-1, 1], positive ahead
  double strafe = 0;   // [-1, 1], positive to the left (REP-103)
  double turn = 0;     // [-1, 1], positive counter-clockwise
  // An impulse: reported in exactly one poll() result per press, then back to kNone.
  Action action = Action::kNone;
  // An impulse like `action`: the operator pressed the "training on/off" control.
  bool toggle_training = false;
  // Sticky: once the operator asked to quit, every later result says so.
  bool quit = false;

  bool moving() const { return forward != 0 || strafe != 0 || turn != 0; }
};

enum class InputError : std::uint8_t {
  kNone = 0,
  kDeviceGone,  // EOF, ENODEV, a hung-up terminal: unplugged or closed. Permanent.
  kReadFailed,  // any other read/poll failure (errno in PollResult). Permanent.
};

// A short, static, human-readable name ("device gone"); never allocates.
const char* to_string(InputError error);

struct PollResult {
  // The latest command. Zero motion and no action whenever `error` is set: a robot whose
  // trainer lost the device must stop.
  OperatorCommand command;
  InputError error = InputError::kNone;
  int error_number = 0;  // errno behind the error, 0 for a plain end of file
  bool ok() const { return error == InputError::kNone; }
};

// What every source keeps beside its axes: its error (permanent), the quit request (sticky)
// and the impulses (action, training toggle) seen since its last result.
struct SourceState {
  Action action = Action::kNone;
  bool toggle_training = false;
  bool quit = false;
  InputError error = InputError::kNone;
  int error_number = 0;

  bool failed() const { return error != InputError::kNone; }
  // A failure forgets the impulses: a robot whose trainer lost the device does not kick.
  void fail(InputError e, int number) {
    error = e;
    error_number = number;
    action = Action::kNone;
    toggle_training = false;
  }
  // A result with the error and the quit request and, while there is no error, the impulses,
  // each in exactly this one result. The source adds its axes when the result is ok().
  PollResult take_result() {
    PollResult r;
    r.error = error;
    r.error_number = error_number;
    r.command.quit = quit;
    if (failed()) return r;
    r.command.action = action;
    r.command.toggle_training = toggle_training;
    action = Action::kNone;
    toggle_training = false;
    return r;
  }
};

class InputOpenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;  // message: "<path>: <problem>"
};

class InputSource {
 public:
  virtual ~InputSource() = default;
  InputSource() = default;
  InputSource(const InputSource&) = delete;
  InputSource& operator=(const InputSource&) = delete;

  // Waits at most `timeout` for input (0: just look), consumes everything available and
  // returns the latest command. Returns early as soon as input arrived. Once a source has
  // failed it keeps returning that error (and a zero command) without touching the device.
  virtual PollResult poll(std::chrono::milliseconds timeout) = 0;

  // Input that was rejected and never acted on (malformed events, unknown keys, ...).
  virtual std::uint64_t rejected() const = 0;
};

}  // namespace tacit::teleop
