#include "tacit/teleop/keyboard_source.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace tacit::teleop {

namespace {
constexpr unsigned char kCtrlC = 0x03;
constexpr unsigned char kEsc = 0x1b;
constexpr int kMaxReadsPerPoll = 64;  // bounded work per tick, even under a flood of input
}  // namespace

KeyboardParams KeyboardParams::from_config(const ConfigNode& node) {
  node.expect_only({"release_after_ms", "first_release_after_ms"});
  KeyboardParams p;
  auto whole_ms = [&](const char* key, int fallback) {
    if (!node.has(key)) return fallback;
    const double v = node.number(key, 20, 5000);
    if (v != static_cast<int>(v)) node.fail(key, "must be a whole number of milliseconds");
    return static_cast<int>(v);
  };
  p.release_after_ms = whole_ms("release_after_ms", p.release_after_ms);
  p.first_release_after_ms = whole_ms("first_release_after_ms", p.first_release_after_ms);
  if (p.first_release_after_ms < p.release_after_ms) {
    node.fail("first_release_after_ms", "must not be shorter than release_after_ms");
  }
  return p;
}

KeyboardSource::KeyboardSource(int fd, KeyboardParams params, NowFn now)
    : fd_(fd), params_(params), now_(now), terminal_(fd) {}

void KeyboardSource::press(Axis axis, int direction, Clock::time_point t) {
  HeldKey& key = held_[axis];
  key.repeated = key.direction == direction;
  key.direction = direction;
  key.last_seen = t;
}

void KeyboardSource::handle(unsigned char byte, Clock::time_point t) {
  switch (escape_) {  // skip escape sequences whole, so "ESC [ A" is not an 'a'
    case Escape::kAfterEsc:
      if (byte == '[') {
        escape_ = Escape::kCsi;
        return;
      }
      if (byte == 'O') {
        escape_ = Escape::kSs3;
        return;
      }
      escape_ = Escape::kNone;  // a lone Esc key; this byte is a key of its own
      break;
    case Escape::kCsi:
      if (byte >= 0x40 && byte <= 0x7e) escape_ = Escape::kNone;
      return;
    case Escape::kSs3:
      escape_ = Escape::kNone;
      return;
    case Escape::kNone:
      break;
  }
  const unsigned char key = (byte >= 'A' && byte <= 'Z') ? byte - 'A' + 'a' : byte;
  switch (key) {
    case 'w':
      press(kForward, +1, t);
      break;
    case 's':
      press(kForward, -1, t);
      break;
    case 'a':
      press(kStrafe, +1, t);
      break;
    case 'd':
      press(kStrafe, -1, t);
      break;
    case 'q':
      press(kTurn, +1, t);
      break;
    case 'e':
      press(kTurn, -1, t);
      break;
    case ' ':
      held_.fill(HeldKey{});
      break;
    case 'k':
      state_.action = Action::kKick;
      break;
    case 'p':
      state_.action = Action::kPass;
      break;
    case 't':
      state_.toggle_training = true;
      break;
    case 'x':
    case kCtrlC:
      state_.quit = true;
      break;
    case kEsc:
      escape_ = Escape::kAfterEsc;
      ++ignored_;
      break;
    default:
      ++ignored_;
      break;
  }
}

void KeyboardSource::fail(InputError error, int error_number) {
  state_.fail(error, error_number);
  held_.fill(HeldKey{});
}

PollResult KeyboardSource::result(Clock::time_point now) {
  PollResult r = state_.take_result();
  if (!r.ok()) return r;
  for (HeldKey& key : held_) {
    const auto limit = std::chrono::milliseconds(key.repeated ? params_.release_after_ms
                                                              : params_.first_release_after_ms);
    if (key.direction != 0 && now - key.last_seen >= limit) key = HeldKey{};
  }
  r.command.forward = held_[kForward].direction;
  r.command.strafe = held_[kStrafe].direction;
  r.command.turn = held_[kTurn].direction;
  return r;
}

PollResult KeyboardSource::poll(std::chrono::milliseconds timeout) {
  if (state_.failed()) return result(now_());
  int wait_ms = static_cast<int>(std::max<std::int64_t>(timeout.count(), 0));
  unsigned char buffer[256];
  for (int reads = 0; reads < kMaxReadsPerPoll; ++reads) {
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, wait_ms);
    wait_ms = 0;  // only the first look waits; after that, drain what is there
    if (ready < 0) {
      if (errno != EINTR) fail(InputError::kReadFailed, errno);
      break;
    }
    if (ready == 0) break;
    if ((pfd.revents & POLLNVAL) != 0) {
      fail(InputError::kReadFailed, EBADF);
      break;
    }
    if ((pfd.revents & POLLIN) == 0) {  // POLLHUP / POLLERR and nothing left to read
      fail(InputError::kDeviceGone, 0);
      break;
    }
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
      // A pseudo-terminal whose master closed, or a terminal that hung up, reads EIO.
      fail(errno == EIO || errno == ENXIO || errno == ENODEV ? InputError::kDeviceGone
                                                             : InputError::kReadFailed,
           errno);
      break;
    }
    if (n == 0) {
      fail(InputError::kDeviceGone, 0);
      break;
    }
    const Clock::time_point t = now_();
    for (ssize_t i = 0; i < n; ++i) handle(buffer[i], t);
  }
  return result(now_());
}

}  // namespace tacit::teleop
