#include "tacit/teleop/joystick_source.hpp"

#include <fcntl.h>
#include <linux/joystick.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>

namespace tacit::teleop {

static_assert(sizeof(js_event) == 8, "the Linux joystick API's record is 8 bytes");

namespace {

constexpr double kFullScale = 32767.0;

std::string describe_binding(const char* name, const AxisBinding& b) {
  return std::string(name) + " axis " + std::to_string(b.axis);
}

int read_index(const ConfigNode& node, const char* key, int fallback, int lo, int hi) {
  if (!node.has(key)) return fallback;
  const double v = node.number(key, lo, hi);
  if (v != std::floor(v)) node.fail(key, "must be a whole number");
  return static_cast<int>(v);
}

AxisBinding read_binding(const ConfigNode& parent, const char* key, AxisBinding fallback) {
  const auto node = parent.maybe_child(key);
  if (!node) return fallback;
  node->expect_only({"axis", "invert"});
  AxisBinding b;
  b.axis = read_index(*node, "axis", fallback.axis, 0, JoystickSource::kMaxAxes - 1);
  b.invert = node->get_or<bool>("invert", fallback.invert);
  return b;
}

}  // namespace

JoystickParams JoystickParams::from_config(const ConfigNode& node) {
  node.expect_only({"forward", "strafe", "turn", "dead_zone_fraction", "kick_button", "pass_button",
                    "toggle_training_button", "quit_button", "axis_count", "button_count"});
  JoystickParams p;
  p.forward = read_binding(node, "forward", p.forward);
  p.strafe = read_binding(node, "strafe", p.strafe);
  p.turn = read_binding(node, "turn", p.turn);
  p.dead_zone_fraction = node.number_or("dead_zone_fraction", p.dead_zone_fraction, 0, 0.95);
  p.kick_button =
      read_index(node, "kick_button", p.kick_button, 0, JoystickSource::kMaxButtons - 1);
  p.pass_button =
      read_index(node, "pass_button", p.pass_button, 0, JoystickSource::kMaxButtons - 1);
  p.toggle_training_button = read_index(node, "toggle_training_button", p.toggle_training_button,
                                        -1, JoystickSource::kMaxButtons - 1);
  p.quit_button =
      read_index(node, "quit_button", p.quit_button, -1, JoystickSource::kMaxButtons - 1);
  p.axis_count = read_index(node, "axis_count", p.axis_count, 1, JoystickSource::kMaxAxes);
  p.button_count = read_index(node, "button_count", p.button_count, 1, JoystickSource::kMaxButtons);
  if (const std::string problem = p.validate(); !problem.empty()) node.fail("", problem);
  return p;
}

std::string JoystickParams::validate() const {
  if (!(dead_zone_fraction >= 0 && dead_zone_fraction <= 0.95)) {
    return "dead_zone_fraction must be in [0, 0.95]";
  }
  if (axis_count < 1 || axis_count > JoystickSource::kMaxAxes) {
    return "axis_count must be in [1, " + std::to_string(JoystickSource::kMaxAxes) + "]";
  }
  if (button_count < 1 || button_count > JoystickSource::kMaxButtons) {
    return "button_count must be in [1, " + std::to_string(JoystickSource::kMaxButtons) + "]";
  }
  const std::pair<const char*, const AxisBinding*> axes[] = {
      {"forward", &forward}, {"strafe", &strafe}, {"turn", &turn}};
  for (std::size_t i = 0; i < 3; ++i) {
    if (axes[i].second->axis < 0 || axes[i].second->axis >= axis_count) {
      return describe_binding(axes[i].first, *axes[i].second) + " is not below axis_count " +
             std::to_string(axis_count);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (axes[i].second->axis == axes[j].second->axis) {
        return std::string(axes[i].first) + " and " + axes[j].first + " use the same axis " +
               std::to_string(axes[i].second->axis);
      }
    }
  }
  const std::pair<const char*, int> buttons[] = {{"kick_button", kick_button},
                                                 {"pass_button", pass_button},
                                                 {"toggle_training_button", toggle_training_button},
                                                 {"quit_button", quit_button}};
  for (std::size_t i = 0; i < 4; ++i) {
    const int b = buttons[i].second;
    const bool optional = i >= 2;
    if (b == -1 && optional) continue;
    if (b < 0 || b >= button_count) {
      return std::string(buttons[i].first) + " " + std::to_string(b) +
             " is not below button_count " + std::to_string(button_count);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (b == buttons[j].second) {
        return std::string(buttons[i].first) + " and " + buttons[j].first +
               " use the same button " + std::to_string(b);
      }
    }
  }
  return "";
}

JoystickSource::JoystickSource(const std::string& path, const JoystickParams& params)
    : params_(params) {
  if (const std::string problem = params_.validate(); !problem.empty()) {
    throw InputOpenError(path + ": " + problem);
  }
  // Blocking open: a FIFO's open waits for its writer, so the first read cannot mistake
  // "nobody has connected yet" for end of file. Reads are non-blocking afterwards.
  do {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  } while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) {
    throw InputOpenError(path + ": cannot open: " + std::system_category().message(errno));
  }
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags < 0 || ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK) < 0) {
    const int err = errno;
    ::close(fd_);
    throw InputOpenError(path + ": fcntl: " + std::system_category().message(err));
  }

  axis_count_ = params_.axis_count;
  button_count_ = params_.button_count;
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && S_ISCHR(st.st_mode)) {
    unsigned char axes = 0, buttons = 0;
    if (::ioctl(fd_, JSIOCGAXES, &axes) == 0 && ::ioctl(fd_, JSIOCGBUTTONS, &buttons) == 0) {
      axis_count_ = std::min<int>(axes, kMaxAxes);
      button_count_ = std::min<int>(buttons, kMaxButtons);
    } else {
      ::close(fd_);
      throw InputOpenError(path + ": not a joystick device (JSIOCGAXES failed)");
    }
    JoystickParams on_device = params_;
    on_device.axis_count = std::max(axis_count_, 1);
    on_device.button_count = std::max(button_count_, 1);
    if (const std::string problem = on_device.validate(); !problem.empty()) {
      ::close(fd_);
      throw InputOpenError(path + ": the device has " + std::to_string(axis_count_) + " axes and " +
                           std::to_string(button_count_) + " buttons: " + problem);
    }
  }
}

JoystickSource::~JoystickSource() {
  if (fd_ >= 0) ::close(fd_);
}

void JoystickSource::fail(InputError error, int error_number) {
  state_.fail(error, error_number);
  axes_.fill(0);
  if (partial_size_ != 0) ++stats_.rejected_events;  // a record cut short by the end
  partial_size_ = 0;
  ::close(fd_);
  fd_ = -1;
}

void JoystickSource::apply(const unsigned char* record) {
  js_event e;
  std::memcpy(&e, record, sizeof e);
  const bool init = (e.type & JS_EVENT_INIT) != 0;
  const unsigned type = e.type & ~static_cast<unsigned>(JS_EVENT_INIT);
  if (type == JS_EVENT_AXIS) {
    if (e.number >= axis_count_) {
      ++stats_.rejected_events;
      return;
    }
    axes_[e.number] = e.value;
  } else if (type == JS_EVENT_BUTTON) {
    if (e.number >= button_count_ || (e.value != 0 && e.value != 1)) {
      ++stats_.rejected_events;
      return;
    }
    // A press is an impulse. INIT events report the state at open time, not a press.
    if (e.value == 1 && !init) {
      const int b = e.number;
      if (b == params_.kick_button) state_.action = Action::kKick;
      if (b == params_.pass_button) state_.action = Action::kPass;
      if (b == params_.toggle_training_button) state_.toggle_training = true;
      if (b == params_.quit_button) state_.quit = true;
    }
  } else {
    ++stats_.rejected_events;
    return;
  }
  ++stats_.events;
}

double JoystickSource::axis_value(const AxisBinding& binding) const {
  double v = std::clamp(axes_[static_cast<std::size_t>(binding.axis)] / kFullScale, -1.0, 1.0);
  if (binding.invert) v = -v;
  // Rescaled past the dead zone so the command is continuous: just outside it reads ~0.
  const double dz = params_.dead_zone_fraction;
  const double magnitude = std::abs(v);
  if (magnitude <= dz) return 0.0;
  return std::copysign((magnitude - dz) / (1.0 - dz), v);
}

PollResult JoystickSource::result() {
  PollResult r = state_.take_result();
  if (!r.ok()) return r;
  r.command.forward = axis_value(params_.forward);
  r.command.strafe = axis_value(params_.strafe);
  r.command.turn = axis_value(params_.turn);
  return r;
}

PollResult JoystickSource::poll(std::chrono::milliseconds timeout) {
  if (state_.failed()) return result();
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, static_cast<int>(std::max<std::int64_t>(timeout.count(), 0)));
  if (ready < 0) {
    if (errno != EINTR) fail(InputError::kReadFailed, errno);
    return result();
  }
  if (ready == 0) return result();
  if ((pfd.revents & POLLNVAL) != 0) {
    fail(InputError::kReadFailed, EBADF);
    return result();
  }
  // Drain everything available. POLLHUP (a FIFO's writer left) still lets us read what is
  // buffered; read() then reports end of file.
  unsigned char buffer[64 * sizeof(js_event)];
  for (;;) {
    std::memcpy(buffer, partial_.data(), partial_size_);
    const ssize_t n = ::read(fd_, buffer + partial_size_, sizeof buffer - partial_size_);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      fail(errno == ENODEV ? InputError::kDeviceGone : InputError::kReadFailed, errno);
      break;
    }
    if (n == 0) {
      fail(InputError::kDeviceGone, 0);
      break;
    }
    const std::size_t total = partial_size_ + static_cast<std::size_t>(n);
    std::size_t offset = 0;
    for (; offset + sizeof(js_event) <= total; offset += sizeof(js_event)) apply(buffer + offset);
    partial_size_ = total - offset;
    std::memcpy(partial_.data(), buffer + offset, partial_size_);
  }
  return result();
}

}  // namespace tacit::teleop
