// The keyboard source through a pseudo-terminal: keys go in on the master, the source
// reads the slave. Key releases are timed by a fake clock, so nothing here depends on how
// fast the machine is.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>

#include "tacit/teleop/keyboard_source.hpp"

namespace tacit::teleop {
namespace {

using std::chrono::milliseconds;
using Clock = KeyboardSource::Clock;

Clock::time_point g_fake_now{};
Clock::time_point fake_now() { return g_fake_now; }
void set_fake_ms(int ms) { g_fake_now = Clock::time_point(milliseconds(ms)); }

termios attributes(int fd) {
  termios t{};
  EXPECT_EQ(::tcgetattr(fd, &t), 0);
  return t;
}

::testing::AssertionResult same_settings(const termios& a, const termios& b) {
  if (a.c_iflag != b.c_iflag) return ::testing::AssertionFailure() << "c_iflag differs";
  if (a.c_oflag != b.c_oflag) return ::testing::AssertionFailure() << "c_oflag differs";
  if (a.c_cflag != b.c_cflag) return ::testing::AssertionFailure() << "c_cflag differs";
  if (a.c_lflag != b.c_lflag) return ::testing::AssertionFailure() << "c_lflag differs";
  if (std::memcmp(a.c_cc, b.c_cc, sizeof a.c_cc) != 0) {
    return ::testing::AssertionFailure() << "c_cc differs";
  }
  if (cfgetispeed(&a) != cfgetispeed(&b) || cfgetospeed(&a) != cfgetospeed(&b)) {
    return ::testing::AssertionFailure() << "speed differs";
  }
  return ::testing::AssertionSuccess();
}

bool is_raw(const termios& t) {
  return (t.c_lflag & (ICANON | ECHO | ISIG | IEXTEN)) == 0 && (t.c_iflag & (ICRNL | IXON)) == 0;
}

class Pty : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(::openpty(&master_, &slave_, nullptr, nullptr, nullptr), 0);
    before_ = attributes(slave_);
    ASSERT_FALSE(is_raw(before_));  // a fresh pty is in line mode: the checks below mean something
    set_fake_ms(0);
  }
  void TearDown() override {
    if (master_ >= 0) ::close(master_);
    if (slave_ >= 0) ::close(slave_);
  }
  void type(const std::string& keys) {
    ASSERT_EQ(::write(master_, keys.data(), keys.size()), static_cast<ssize_t>(keys.size()));
  }
  // A pty hands bytes to the slave asynchronously: poll until `done` holds (or give up).
  static PollResult poll_until(KeyboardSource& source,
                               const std::function<bool(const PollResult&)>& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    PollResult r = source.poll(milliseconds(50));
    while (!done(r) && std::chrono::steady_clock::now() < deadline) {
      r = source.poll(milliseconds(50));
    }
    return r;
  }
  void close_master() {
    ::close(master_);
    master_ = -1;
  }

  int master_ = -1;
  int slave_ = -1;
  termios before_{};
};

TEST_F(Pty, RawWhileAliveAndRestoredAfter) {
  {
    KeyboardSource source(slave_, {}, fake_now);
    const termios during = attributes(slave_);
    EXPECT_TRUE(is_raw(during));
    EXPECT_EQ(during.c_oflag, before_.c_oflag);  // output processing untouched
    EXPECT_TRUE(source.terminal().active());
  }
  EXPECT_TRUE(same_settings(attributes(slave_), before_));
}

TEST_F(Pty, RestoredWhenAnExceptionLeavesTheScope) {
  try {
    KeyboardSource source(slave_, {}, fake_now);
    ASSERT_TRUE(is_raw(attributes(slave_)));
    throw std::runtime_error("something failed mid-session");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(same_settings(attributes(slave_), before_));
}

extern "C" void restore_on_usr1(int) { restore_raw_terminals(); }

TEST_F(Pty, RestoreFunctionWorksFromASignalHandler) {
  struct sigaction sa {};
  struct sigaction old {};
  sa.sa_handler = restore_on_usr1;
  sigemptyset(&sa.sa_mask);
  ASSERT_EQ(::sigaction(SIGUSR1, &sa, &old), 0);
  {
    KeyboardSource source(slave_, {}, fake_now);
    ASSERT_TRUE(is_raw(attributes(slave_)));
    ASSERT_EQ(::raise(SIGUSR1), 0);  // the handler has run when raise() returns
    EXPECT_TRUE(same_settings(attributes(slave_), before_));
  }
  EXPECT_TRUE(same_settings(attributes(slave_), before_));  // the destructor restores again
  ::sigaction(SIGUSR1, &old, nullptr);
}

extern "C" void restore_and_exit_on_int(int) {
  restore_raw_terminals();
  ::_exit(0);
}

// A whole process in raw mode, stopped by SIGINT from outside (as `kill -INT` or a
// launcher would): its handler calls the restore function, and the terminal it leaves
// behind is as it found it.
TEST_F(Pty, ProcessKilledBySigintLeavesTheTerminalRestored) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    struct sigaction sa {};
    sa.sa_handler = restore_and_exit_on_int;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, nullptr);
    try {
      KeyboardSource source(slave_);
      if (::write(ready[1], "r", 1) != 1) ::_exit(3);
      for (;;) source.poll(milliseconds(1000));
    } catch (...) {
      ::_exit(4);
    }
  }
  ::close(ready[1]);
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  EXPECT_TRUE(is_raw(attributes(slave_)));  // the settings belong to the tty, shared
  ASSERT_EQ(::kill(child, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child did not exit through its handler";
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(same_settings(attributes(slave_), before_));
}

TEST_F(Pty, KeysDriveTheAxes) {
  KeyboardSource source(slave_, {}, fake_now);
  PollResult r = source.poll(milliseconds(0));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.command.moving());

  type("w");
  r = poll_until(source, [](const PollResult& p) { return p.command.forward == 1.0; });
  EXPECT_EQ(r.command.forward, 1.0);
  type("a");
  r = poll_until(source, [](const PollResult& p) { return p.command.strafe == 1.0; });
  EXPECT_EQ(r.command.forward, 1.0);  // held keys combine
  type("e");
  r = poll_until(source, [](const PollResult& p) { return p.command.turn == -1.0; });
  EXPECT_EQ(r.command.strafe, 1.0);
  type("s");  // the opposite key takes over at once
  r = poll_until(source, [](const PollResult& p) { return p.command.forward == -1.0; });
  EXPECT_EQ(r.command.forward, -1.0);
  type("dq");
  r = poll_until(source, [](const PollResult& p) { return p.command.turn == 1.0; });
  EXPECT_EQ(r.command.strafe, -1.0);
  type(" ");  // stop
  r = poll_until(source, [](const PollResult& p) { return !p.command.moving(); });
  EXPECT_FALSE(r.command.moving());
  type("W");  // caps lock on
  r = poll_until(source, [](const PollResult& p) { return p.command.forward == 1.0; });
  EXPECT_EQ(r.command.forward, 1.0);
  EXPECT_EQ(source.rejected(), 0u);
  EXPECT_FALSE(r.command.quit);
}

TEST_F(Pty, ActionsAndTrainingToggleAreImpulses) {
  KeyboardSource source(slave_, {}, fake_now);
  type("k");
  PollResult r =
      poll_until(source, [](const PollResult& p) { return p.command.action != Action::kNone; });
  EXPECT_EQ(r.command.action, Action::kKick);
  EXPECT_EQ(source.poll(milliseconds(0)).command.action, Action::kNone);
  type("p");
  r = poll_until(source, [](const PollResult& p) { return p.command.action != Action::kNone; });
  EXPECT_EQ(r.command.action, Action::kPass);
  type("t");
  r = poll_until(source, [](const PollResult& p) { return p.command.toggle_training; });
  EXPECT_TRUE(r.command.toggle_training);
  EXPECT_FALSE(source.poll(milliseconds(0)).command.toggle_training);
  EXPECT_FALSE(r.command.moving());
}

TEST_F(Pty, QuitByXOrCtrlC) {
  {
    KeyboardSource source(slave_, {}, fake_now);
    type("x");
    const PollResult r = poll_until(source, [](const PollResult& p) { return p.command.quit; });
    EXPECT_TRUE(r.command.quit);
    EXPECT_TRUE(source.poll(milliseconds(0)).command.quit);  // sticky
  }
  {
    KeyboardSource source(slave_, {}, fake_now);
    // Raw mode turns off ISIG, so Ctrl-C reaches the source as a byte instead of a signal.
    type("\x03");
    const PollResult r = poll_until(source, [](const PollResult& p) { return p.command.quit; });
    EXPECT_TRUE(r.command.quit);
  }
}

TEST_F(Pty, OtherKeysAndEscapeSequencesAreIgnored) {
  KeyboardSource source(slave_, {}, fake_now);
  // Arrow left is ESC [ D: its 'D' must not strafe. 'q' (turn) marks the end.
  type(
      "\x1b[D"
      "q");
  PollResult r = poll_until(source, [](const PollResult& p) { return p.command.turn == 1.0; });
  EXPECT_EQ(r.command.strafe, 0.0);
  EXPECT_EQ(source.rejected(), 1u);
  // F1 is ESC O P: its 'P' must not pass. Shift+arrow is ESC [ 1 ; 2 A.
  type(
      "\x1bOP\x1b[1;2A"
      "e");
  r = poll_until(source, [](const PollResult& p) { return p.command.turn == -1.0; });
  EXPECT_EQ(r.command.action, Action::kNone);
  EXPECT_EQ(r.command.strafe, 0.0);
  EXPECT_EQ(source.rejected(), 3u);
  // A lone Esc key, then a real 'a'; an unknown 'z'.
  type(
      "\x1b"
      "az");
  r = poll_until(source, [](const PollResult& p) { return p.command.strafe == 1.0; });
  EXPECT_EQ(r.command.strafe, 1.0);
  r = poll_until(source, [&](const PollResult&) { return source.rejected() == 5u; });
  EXPECT_EQ(source.rejected(), 5u);
  EXPECT_EQ(r.command.action, Action::kNone);
}

TEST_F(Pty, KeysReleaseAfterTheirTimeouts) {
  KeyboardParams params;  // 600 ms before the first repeat, 300 ms after
  ASSERT_EQ(params.first_release_after_ms, 600);
  ASSERT_EQ(params.release_after_ms, 300);
  KeyboardSource source(slave_, params, fake_now);
  // Types `keys` while the fake clock reads `ms`, then waits until they have been read:
  // the trailing 'z' is ignored, so rejected() going up shows the source got that far.
  auto type_at = [&](int ms, const std::string& keys) {
    set_fake_ms(ms);
    const std::uint64_t seen = source.rejected();
    type(keys + "z");
    poll_until(source, [&](const PollResult&) { return source.rejected() > seen; });
    ASSERT_GT(source.rejected(), seen);
  };

  type_at(1000, "w");  // a tap
  set_fake_ms(1599);
  EXPECT_EQ(source.poll(milliseconds(0)).command.forward, 1.0);  // still waiting for a repeat
  set_fake_ms(1600);
  EXPECT_EQ(source.poll(milliseconds(0)).command.forward, 0.0);  // released

  type_at(2000, "a");  // pressed ...
  set_fake_ms(2450);
  EXPECT_EQ(source.poll(milliseconds(0)).command.strafe, 1.0);
  type_at(2500, "a");  // ... and repeating (after the terminal's repeat delay)
  type_at(2540, "a");
  set_fake_ms(2839);
  EXPECT_EQ(source.poll(milliseconds(0)).command.strafe, 1.0);
  set_fake_ms(2840);  // 300 ms after the last repeat
  EXPECT_EQ(source.poll(milliseconds(0)).command.strafe, 0.0);
}

TEST_F(Pty, HangupStopsTheRobot) {
  KeyboardSource source(slave_, {}, fake_now);
  type("w");
  PollResult r = poll_until(source, [](const PollResult& p) { return p.command.forward == 1.0; });
  ASSERT_EQ(r.command.forward, 1.0);
  close_master();
  r = poll_until(source, [](const PollResult& p) { return !p.ok(); });
  EXPECT_EQ(r.error, InputError::kDeviceGone);
  EXPECT_FALSE(r.command.moving());
  EXPECT_EQ(source.poll(milliseconds(0)).error, InputError::kDeviceGone);
}

TEST(Keyboard, NotATerminalIsAnOpenError) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  EXPECT_THROW(KeyboardSource source(fds[0]), InputOpenError);
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(Keyboard, ParamsFromYaml) {
  const KeyboardParams p = KeyboardParams::from_config(
      ConfigNode::from_string("release_after_ms: 250\nfirst_release_after_ms: 700\n", "k.yaml"));
  EXPECT_EQ(p.release_after_ms, 250);
  EXPECT_EQ(p.first_release_after_ms, 700);
  EXPECT_THROW(KeyboardParams::from_config(ConfigNode::from_string("release_ms: 3\n", "k")),
               ConfigError);
  EXPECT_THROW(KeyboardParams::from_config(ConfigNode::from_string(
                   "release_after_ms: 500\nfirst_release_after_ms: 400\n", "k")),
               ConfigError);
}

}  // namespace
}  // namespace tacit::teleop
