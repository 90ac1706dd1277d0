#pragma once
// A joystick through the Linux joystick API (linux/joystick.h): fixed 8-byte `struct
// js_event` records read from /dev/input/jsN, or from a FIFO that carries the same records
// (tests, replaying a recorded session).
//
// Every event is checked before it is used (STYLE: check inputs at the boundary): an event
// whose type is not exactly AXIS or BUTTON (optionally with the INIT bit), an axis or button
// number the device does not have, or a button value other than 0/1 is counted in
// rejected() and never acted on. A record split across reads is reassembled. End of file or
// ENODEV (unplugged) is InputError::kDeviceGone, and the command drops to zero.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "tacit/config.hpp"
#include "tacit/teleop/input_source.hpp"

namespace tacit::teleop {

// One command axis taken from one joystick axis.
struct AxisBinding {
  int axis = 0;         // joystick axis number (js_event.number)
  bool invert = false;  // negate it, e.g. stick Y, which reads negative when pushed up
};

struct JoystickParams {
  // Defaults fit the common xpad layout (0/1 left stick X/Y, 3 right stick X): left stick
  // drives, right stick turns; pushing a stick up or right reads positive after inversion.
  AxisBinding forward{1, true};     // stick up is negative in js_event: forward is its negation
  AxisBinding strafe{0, true};      // stick right is positive; strafe is positive to the left
  AxisBinding turn{3, true};        // right stick right is positive; turn is positive CCW
  double dead_zone_fraction = 0.1;  // |axis| below this fraction of full scale reads 0
  int kick_button = 0;
  int pass_button = 1;
  int toggle_training_button = -1;  // -1: no such button
  int quit_button = -1;             // -1: no such button
  // How many axes and buttons the source has when it is not a joystick device (a FIFO);
  // for a device, the driver's own counts (JSIOCGAXES/JSIOCGBUTTONS) are used instead.
  int axis_count = 8;
  int button_count = 16;

  // Reads the keys above (axes as maps: `forward: {axis: 1, invert: true}`); missing keys
  // keep their defaults, unknown keys and bad values are ConfigErrors.
  static JoystickParams from_config(const ConfigNode& node);
  // The first inconsistency (an axis or button out of range or used twice, a dead zone
  // outside [0, 0.95]), or "" when the parameters are usable.
  std::string validate() const;
};

struct JoystickStats {
  std::uint64_t events = 0;           // well-formed events applied
  std::uint64_t rejected_events = 0;  // malformed events, plus a partial record at EOF
};

class JoystickSource final : public InputSource {
 public:
  static constexpr int kMaxAxes = 64;
  static constexpr int kMaxButtons = 128;

  // Opens `path` for reading. A FIFO's open waits for its writer, as FIFOs do. Throws
  // InputOpenError if the path cannot be opened or the map does not fit the device.
  JoystickSource(const std::string& path, const JoystickParams& params);
  ~JoystickSource() override;

  PollResult poll(std::chrono::milliseconds timeout) override;
  std::uint64_t rejected() const override { return stats_.rejected_events; }
  const JoystickStats& stats() const { return stats_; }
  int axis_count() const { return axis_count_; }
  int button_count() const { return button_count_; }

 private:
  void apply(const unsigned char* record);
  void fail(InputError error, int error_number);
  double axis_value(const AxisBinding& binding) const;
  PollResult result();

  JoystickParams params_;
  int fd_ = -1;
  int axis_count_ = 0;
  int button_count_ = 0;
  std::array<std::int16_t, kMaxAxes> axes_{};
  std::array<unsigned char, 8> partial_{};  // sizeof(struct js_event), checked in the .cpp
  std::size_t partial_size_ = 0;
  SourceState state_;
  JoystickStats stats_;
};

}  // namespace tacit::teleop
