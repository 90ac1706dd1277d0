#include "tacit/teleop/raw_terminal.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <string>
#include <system_error>

#include "tacit/teleop/input_source.hpp"

namespace tacit::teleop {

namespace {

// The registry the signal path walks. A slot goes kFree -> kClaimed (being filled by its
// owner) -> kRaw (published: fd and settings are complete) -> kFree. Signal handlers only
// read kRaw slots, and std::atomic<int> is lock-free, so this is async-signal-safe.
enum SlotState : int { kFree = 0, kClaimed = 1, kRaw = 2 };
constexpr int kSlots = 8;

struct Slot {
  std::atomic<int> state{kFree};
  int fd = -1;
  termios saved{};
};
static_assert(std::atomic<int>::is_always_lock_free);

Slot g_slots[kSlots];
std::atomic<bool> g_atexit_installed{false};

void restore_at_exit() { restore_raw_terminals(); }

[[noreturn]] void fail(int fd, const char* what, int err) {
  throw InputOpenError("terminal fd " + std::to_string(fd) + ": " + what + ": " +
                       std::system_category().message(err));
}

int set_attr(int fd, const termios& t) {
  while (::tcsetattr(fd, TCSANOW, &t) != 0) {
    if (errno != EINTR) return errno;
  }
  return 0;
}

}  // namespace

RawTerminal::RawTerminal(int fd) : fd_(fd) {
  if (::isatty(fd) != 1) fail(fd, "not a terminal", ENOTTY);
  if (::tcgetattr(fd, &saved_) != 0) fail(fd, "tcgetattr", errno);

  int slot = -1;
  for (int i = 0; i < kSlots && slot < 0; ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kClaimed)) slot = i;
  }
  if (slot < 0) {
    throw InputOpenError("terminal fd " + std::to_string(fd) + ": too many raw terminals");
  }
  g_slots[slot].fd = fd;
  g_slots[slot].saved = saved_;
  g_slots[slot].state.store(kRaw, std::memory_order_release);  // published before going raw
  if (!g_atexit_installed.exchange(true)) std::atexit(restore_at_exit);

  termios raw = saved_;
  raw.c_iflag &= ~static_cast<tcflag_t>(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL |
                                        IXON | IXOFF);
  raw.c_lflag &= ~static_cast<tcflag_t>(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
  raw.c_cc[VMIN] = 1;  // reads follow poll(), so they never wait
  raw.c_cc[VTIME] = 0;
  if (const int err = set_attr(fd, raw); err != 0) {
    g_slots[slot].state.store(kFree, std::memory_order_release);
    set_attr(fd, saved_);
    fail(fd, "tcsetattr", err);
  }
  slot_ = slot;
}

RawTerminal::~RawTerminal() { restore(); }

void RawTerminal::restore() noexcept {
  if (slot_ < 0) return;
  set_attr(fd_, saved_);
  g_slots[slot_].state.store(kFree, std::memory_order_release);
  slot_ = -1;
}

void restore_raw_terminals() noexcept {
  const int saved_errno = errno;  // a signal handler must not clobber errno
  for (Slot& slot : g_slots) {
    if (slot.state.load(std::memory_order_acquire) == kRaw) set_attr(slot.fd, slot.saved);
  }
  errno = saved_errno;
}

}  // namespace tacit::teleop
