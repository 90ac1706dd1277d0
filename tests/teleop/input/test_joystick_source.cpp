// The joystick reader fed `struct js_event` records through a FIFO, as the kernel would
// deliver them from /dev/input/jsN: INIT events, a record split across writes, bogus
// records, and the end of the stream.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "tacit/teleop/joystick_source.hpp"

namespace tacit::teleop {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

// The reader consumes what is already in the pipe; a FIFO write is in the pipe when it
// returns, so a poll after a write always sees it. The timeout only bounds a broken run.
constexpr milliseconds kWait{1000};

js_event event(unsigned type, unsigned number, int value) {
  js_event e{};
  e.time = 1234;
  e.type = static_cast<__u8>(type);
  e.number = static_cast<__u8>(number);
  e.value = static_cast<__s16>(value);
  return e;
}

class JoystickFifo : public ::testing::Test {
 protected:
  void open_source(const JoystickParams& params = {}) {
    std::string tmpl = (fs::temp_directory_path() / "tacit_js_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
    path_ = dir_ + "/js0";
    ASSERT_EQ(::mkfifo(path_.c_str(), 0600), 0);
    // Both ends of a FIFO wait in open() for the other: the writer opens in a thread.
    std::thread opener([this] { writer_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC); });
    try {
      source_ = std::make_unique<JoystickSource>(path_, params);
    } catch (...) {
      const int unblock = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK);
      opener.join();
      ::close(unblock);
      throw;
    }
    opener.join();
    ASSERT_GE(writer_, 0);
  }
  void TearDown() override {
    source_.reset();
    if (writer_ >= 0) ::close(writer_);
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  void send_bytes(const void* data, std::size_t size) {
    ASSERT_EQ(::write(writer_, data, size), static_cast<ssize_t>(size));
  }
  void send(const js_event& e) { send_bytes(&e, sizeof e); }
  void send_axis(unsigned number, int value) { send(event(JS_EVENT_AXIS, number, value)); }
  void send_button(unsigned number, int value) { send(event(JS_EVENT_BUTTON, number, value)); }
  // What the driver sends on open: every axis and button's state, flagged INIT.
  void send_init_state(int axes, int buttons) {
    for (int a = 0; a < axes; ++a) send(event(JS_EVENT_AXIS | JS_EVENT_INIT, a, 0));
    for (int b = 0; b < buttons; ++b) send(event(JS_EVENT_BUTTON | JS_EVENT_INIT, b, 0));
  }
  PollResult poll() { return source_->poll(kWait); }
  void close_writer() {
    ::close(writer_);
    writer_ = -1;
  }

  std::string dir_;
  std::string path_;
  int writer_ = -1;
  std::unique_ptr<JoystickSource> source_;
};

TEST_F(JoystickFifo, InitEventsThenAxesThroughMapAndDeadZone) {
  open_source();
  send_init_state(8, 16);
  PollResult r = poll();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(source_->stats().events, 24u);
  EXPECT_EQ(source_->rejected(), 0u);
  EXPECT_FALSE(r.command.moving());
  EXPECT_EQ(r.command.action, Action::kNone);

  send_axis(1, -32767);  // left stick fully up: forward
  send_axis(0, 32767);   // left stick fully right: strafe right, i.e. negative
  send_axis(3, -16384);  // right stick half left: turn counter-clockwise
  r = poll();
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r.command.forward, 1.0);
  EXPECT_DOUBLE_EQ(r.command.strafe, -1.0);
  // Past the 10 % dead zone the axis is rescaled: (0.5 - 0.1) / 0.9.
  EXPECT_NEAR(r.command.turn, (16384.0 / 32767.0 - 0.1) / 0.9, 1e-12);

  send_axis(1, 3000);    // 9 % of full scale: inside the dead zone
  send_axis(0, -32768);  // the one value beyond -32767 still reads as full scale
  send_axis(2, 32767);   // an axis nothing is mapped to
  r = poll();
  EXPECT_EQ(r.command.forward, 0.0);
  EXPECT_DOUBLE_EQ(r.command.strafe, 1.0);
  EXPECT_EQ(source_->rejected(), 0u);

  // No new input: the sticks stay where they are.
  r = source_->poll(milliseconds(0));
  EXPECT_DOUBLE_EQ(r.command.strafe, 1.0);
  EXPECT_EQ(source_->stats().events, 30u);
}

TEST_F(JoystickFifo, ConfiguredMapAndInversion) {
  JoystickParams p;
  p.forward = {4, false};
  p.strafe = {5, false};
  p.turn = {0, false};
  p.dead_zone_fraction = 0.0;
  open_source(p);
  send_axis(4, 16384);
  send_axis(5, -32767);
  send_axis(0, 100);
  send_axis(1, 32767);  // the default forward axis: no longer mapped
  const PollResult r = poll();
  EXPECT_NEAR(r.command.forward, 16384.0 / 32767.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.command.strafe, -1.0);
  EXPECT_NEAR(r.command.turn, 100.0 / 32767.0, 1e-12);
}

TEST_F(JoystickFifo, ButtonsAreImpulses) {
  JoystickParams p;
  p.kick_button = 2;
  p.pass_button = 3;
  p.toggle_training_button = 7;
  p.quit_button = 6;
  open_source(p);
  send_init_state(8, 16);
  send(event(JS_EVENT_BUTTON | JS_EVENT_INIT, 2, 1));  // held at open: state, not a press
  EXPECT_EQ(poll().command.action, Action::kNone);

  send_button(2, 1);
  EXPECT_EQ(poll().command.action, Action::kKick);
  EXPECT_EQ(source_->poll(milliseconds(0)).command.action, Action::kNone);  // once per press
  send_button(2, 0);
  EXPECT_EQ(poll().command.action, Action::kNone);

  send_button(3, 1);
  EXPECT_EQ(poll().command.action, Action::kPass);
  send_button(3, 0);
  send_button(2, 1);  // kick after pass, within one poll: the latest press wins
  send_button(2, 0);
  send_button(3, 1);
  EXPECT_EQ(poll().command.action, Action::kPass);

  send_button(0, 1);  // an unassigned button does nothing
  PollResult r = poll();
  EXPECT_EQ(r.command.action, Action::kNone);
  EXPECT_FALSE(r.command.toggle_training);

  send_button(7, 1);
  EXPECT_TRUE(poll().command.toggle_training);
  EXPECT_FALSE(source_->poll(milliseconds(0)).command.toggle_training);

  send_button(6, 1);
  send_button(6, 0);
  EXPECT_TRUE(poll().command.quit);
  EXPECT_TRUE(source_->poll(milliseconds(0)).command.quit);  // sticky
  EXPECT_EQ(source_->rejected(), 0u);
}

TEST_F(JoystickFifo, SplitRecordWaitsForTheRest) {
  open_source();
  const js_event e = event(JS_EVENT_AXIS, 1, -32767);
  const auto* bytes = reinterpret_cast<const unsigned char*>(&e);
  send_bytes(bytes, 3);
  PollResult r = poll();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(source_->stats().events, 0u);
  EXPECT_EQ(r.command.forward, 0.0);

  send_bytes(bytes + 3, 5);
  r = poll();
  EXPECT_EQ(source_->stats().events, 1u);
  EXPECT_DOUBLE_EQ(r.command.forward, 1.0);

  // One and a half records, then the other half: both apply, in order.
  const js_event pair[2] = {event(JS_EVENT_AXIS, 1, 0), event(JS_EVENT_AXIS, 0, 32767)};
  const auto* p = reinterpret_cast<const unsigned char*>(pair);
  send_bytes(p, 12);
  r = poll();
  EXPECT_EQ(r.command.forward, 0.0);
  EXPECT_EQ(r.command.strafe, 0.0);
  send_bytes(p + 12, 4);
  r = poll();
  EXPECT_DOUBLE_EQ(r.command.strafe, -1.0);
  EXPECT_EQ(source_->stats().events, 3u);
  EXPECT_EQ(source_->rejected(), 0u);
}

TEST_F(JoystickFifo, BogusRecordsAreCountedAndNeverActedOn) {
  open_source();  // 8 axes, 16 buttons
  send_axis(1, -32767);
  ASSERT_DOUBLE_EQ(poll().command.forward, 1.0);

  send(event(0x04, 1, 0));                             // unknown type bit
  send(event(JS_EVENT_AXIS | JS_EVENT_BUTTON, 1, 0));  // both types at once
  send(event(JS_EVENT_INIT, 1, 0));                    // INIT alone
  send(event(JS_EVENT_AXIS | 0x40, 1, 0));             // axis plus an unknown bit
  send(event(JS_EVENT_AXIS, 8, 0));                    // axis out of range
  send(event(JS_EVENT_BUTTON, 16, 1));                 // button out of range
  send(event(JS_EVENT_BUTTON, 0, 2));                  // button value that is neither 0 nor 1
  send(event(JS_EVENT_BUTTON | JS_EVENT_INIT, 200, 1));
  PollResult r = poll();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(source_->rejected(), 8u);
  EXPECT_EQ(source_->stats().events, 1u);
  EXPECT_DOUBLE_EQ(r.command.forward, 1.0);  // every bogus record tried to zero it
  EXPECT_EQ(r.command.action, Action::kNone);

  send_axis(1, 0);  // the stream is still in step after them
  r = poll();
  EXPECT_EQ(r.command.forward, 0.0);
  EXPECT_EQ(source_->stats().events, 2u);
}

TEST_F(JoystickFifo, EndOfFileStopsTheRobot) {
  JoystickParams p;
  p.quit_button = 5;
  open_source(p);
  send_axis(1, -32767);
  send_axis(3, 32767);
  send_button(0, 1);
  ASSERT_DOUBLE_EQ(poll().command.forward, 1.0);

  send_button(0, 1);  // a kick still pending ...
  const js_event half = event(JS_EVENT_AXIS, 0, 5);
  send_bytes(&half, 4);  // ... and half a record when the device goes
  close_writer();
  PollResult r = poll();
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error, InputError::kDeviceGone);
  EXPECT_EQ(r.error_number, 0);
  EXPECT_STREQ(to_string(r.error), "device gone");
  EXPECT_EQ(r.command.forward, 0.0);
  EXPECT_EQ(r.command.turn, 0.0);
  EXPECT_EQ(r.command.action, Action::kNone);
  EXPECT_FALSE(r.command.moving());
  EXPECT_EQ(source_->rejected(), 1u);  // the torn record

  r = source_->poll(milliseconds(10));  // it stays gone
  EXPECT_EQ(r.error, InputError::kDeviceGone);
  EXPECT_FALSE(r.command.moving());
}

TEST(JoystickParams, LoadFromYaml) {
  const auto node = ConfigNode::from_string(
      "forward: {axis: 4, invert: false}\n"
      "strafe: {axis: 0}\n"
      "turn: {axis: 2, invert: true}\n"
      "dead_zone_fraction: 0.2\n"
      "kick_button: 5\n"
      "pass_button: 4\n"
      "toggle_training_button: 7\n"
      "axis_count: 6\n"
      "button_count: 11\n",
      "js.yaml");
  const JoystickParams p = JoystickParams::from_config(node);
  EXPECT_EQ(p.forward.axis, 4);
  EXPECT_FALSE(p.forward.invert);
  EXPECT_EQ(p.strafe.axis, 0);
  EXPECT_TRUE(p.strafe.invert);  // the default's inversion when not given
  EXPECT_EQ(p.turn.axis, 2);
  EXPECT_DOUBLE_EQ(p.dead_zone_fraction, 0.2);
  EXPECT_EQ(p.kick_button, 5);
  EXPECT_EQ(p.pass_button, 4);
  EXPECT_EQ(p.toggle_training_button, 7);
  EXPECT_EQ(p.quit_button, -1);
  EXPECT_EQ(p.axis_count, 6);
  EXPECT_EQ(p.button_count, 11);

  const JoystickParams defaults = JoystickParams::from_config(ConfigNode::from_string("{}", "e"));
  EXPECT_EQ(defaults.forward.axis, 1);
  EXPECT_TRUE(defaults.forward.invert);
}

TEST(JoystickParams, RejectsBadYaml) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      JoystickParams::from_config(ConfigNode::from_string(text, "js.yaml"));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_NE(error_of("dead_zone: 0.1\n").find("js.yaml:1: dead_zone: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("forward: {axis: 1, flip: true}\n").find("forward.flip: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("dead_zone_fraction: 1.5\n").find("dead_zone_fraction"), std::string::npos);
  EXPECT_NE(error_of("kick_button: 1.5\n").find("whole number"), std::string::npos);
  EXPECT_NE(error_of("turn: {axis: 1}\n").find("same axis"), std::string::npos);
  EXPECT_NE(error_of("pass_button: 0\n").find("same button"), std::string::npos);
  EXPECT_NE(error_of("axis_count: 2\n").find("not below axis_count"), std::string::npos);
  EXPECT_NE(error_of("forward: {axis: x}\n").find("forward.axis"), std::string::npos);
  EXPECT_EQ(error_of("quit_button: -1\n"), "(accepted)");
}

TEST(JoystickSource, OpenErrorsAreClear) {
  try {
    JoystickSource s("/nonexistent/js9", JoystickParams{});
    FAIL() << "opened a missing device";
  } catch (const InputOpenError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/js9: cannot open"), std::string::npos);
  }
  JoystickParams bad;
  bad.kick_button = 99;
  EXPECT_THROW(JoystickSource("/dev/null", bad), InputOpenError);
  // /dev/null is a character device but not a joystick.
  EXPECT_THROW(JoystickSource("/dev/null", JoystickParams{}), InputOpenError);
}

}  // namespace
}  // namespace tacit::teleop
