#pragma once
// Hosts for multi-host tests, made by the test on this machine: one network namespace per
// host, each joined by a veth pair to a switch namespace, addresses 10.77.0.x/24 that exist
// only inside that test network. Nothing is added to the machine's own namespace.
//
// Links can be made lossy (loss, delay, jitter, both directions of a host's link, like WiFi):
//  * with netem on both ends of the host's veth when the kernel has it (checked at run time),
//  * otherwise with LinkEmulator: the veths' switch ends are not bridged, a thread of the test
//    forwards every frame between them (raw AF_PACKET sockets) and applies the same loss and
//    delay with uniform jitter as netem does (`delay 30ms 10ms` is uniform in [20, 40] ms).
// Without impairments the switch ends are enslaved to a kernel bridge.
//
// Everything is removed when the NetLab goes (also when a test assertion fails); namespaces
// left by a test process that was killed are removed by the next NetLab.

#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace tacit::testing {

struct LinkImpairment {
  double loss = 0;  // probability a frame is lost, per direction
  double delay_ms = 0;
  double jitter_ms = 0;  // uniform in [delay - jitter, delay + jitter]
  bool any() const { return loss > 0 || delay_ms > 0 || jitter_ms > 0; }
};

inline int run_quiet(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str());
}
inline void run_or_throw(const std::string& command) {
  if (run_quiet(command) != 0) throw std::runtime_error("netlab: failed: " + command);
}

// The calling thread works in namespace `ns` until this goes (sockets made meanwhile stay
// there; so do threads started meanwhile, e.g. a DDS participant's).
class EnterNetns {
 public:
  explicit EnterNetns(const std::string& ns) {
    own_ = open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
    const int target = open(("/run/netns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
    if (own_ < 0 || target < 0 || setns(target, CLONE_NEWNET) != 0) {
      if (target >= 0) close(target);
      throw std::runtime_error("netlab: cannot enter namespace " + ns);
    }
    close(target);
  }
  ~EnterNetns() {
    if (own_ >= 0) {
      setns(own_, CLONE_NEWNET);
      close(own_);
    }
  }
  EnterNetns(const EnterNetns&) = delete;
  EnterNetns& operator=(const EnterNetns&) = delete;

 private:
  int own_ = -1;
};

// A userspace switch with netem-like links: every frame that enters from one port leaves by
// every other port (a hub: the hosts' NICs drop frames not for them), after the sender's
// uplink and the receiver's downlink each dropped it with their loss probability or held it
// for their delay +- jitter. Frames are sent in order of their due times (jitter reorders,
// as in netem). The queue is bounded like netem's default limit.
class LinkEmulator {
 public:
  struct Counters {
    std::uint64_t in = 0, lost_in = 0;        // frames from the host; lost on its uplink
    std::uint64_t towards = 0, lost_out = 0;  // frames for the host; lost on its downlink
    std::uint64_t delivered = 0, overflow = 0;
  };

  LinkEmulator(const std::string& switch_ns, const std::vector<std::string>& ports,
               const std::vector<LinkImpairment>& links, std::uint64_t seed)
      : links_(links), rng_(seed) {
    EnterNetns in(switch_ns);  // the sockets below live in the switch namespace
    for (const auto& port : ports) {
      const int fd = socket(AF_PACKET, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, htons(ETH_P_ALL));
      if (fd < 0) throw std::runtime_error("netlab: AF_PACKET socket failed");
      sockaddr_ll addr{};
      addr.sll_family = AF_PACKET;
      addr.sll_protocol = htons(ETH_P_ALL);
      addr.sll_ifindex = static_cast<int>(if_nametoindex(port.c_str()));
      const int one = 1;
      setsockopt(fd, SOL_PACKET, PACKET_IGNORE_OUTGOING, &one, sizeof one);
      if (addr.sll_ifindex == 0 || bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
        close(fd);
        throw std::runtime_error("netlab: cannot bind to " + port);
      }
      fds_.push_back(fd);
    }
    counters_.resize(ports.size());
    thread_ = std::thread([this] { loop(); });
  }
  ~LinkEmulator() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    for (int fd : fds_) close(fd);
  }
  LinkEmulator(const LinkEmulator&) = delete;
  LinkEmulator& operator=(const LinkEmulator&) = delete;

  // Changes port i's link from now on (e.g. cut it with loss 1).
  void set_link(std::size_t i, const LinkImpairment& link) {
    std::lock_guard<std::mutex> lock(mutex_);
    links_[i] = link;
  }
  Counters counters(std::size_t i) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return counters_[i];
  }
  std::size_t max_queue() const { return max_queue_.load(); }

 private:
  using Clock = std::chrono::steady_clock;
  struct Frame {
    Clock::time_point due;
    std::size_t port;
    std::shared_ptr<const std::vector<std::uint8_t>> bytes;
    std::uint64_t order;
    bool operator>(const Frame& o) const { return due != o.due ? due > o.due : order > o.order; }
  };
  static constexpr std::size_t kLimit = 1000 * 8;  // netem's 1000 per link, 8 links at most

  bool lose(const LinkImpairment& l) { return l.loss > 0 && uniform_(rng_) < l.loss; }
  Clock::duration hold(const LinkImpairment& l) {
    double ms = l.delay_ms;
    if (l.jitter_ms > 0) ms += (2 * uniform_(rng_) - 1) * l.jitter_ms;
    return std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double, std::milli>(std::max(0.0, ms)));
  }

  void loop() {
    std::vector<pollfd> pfds;
    for (int fd : fds_) pfds.push_back({fd, POLLIN, 0});
    std::vector<std::uint8_t> buf(65536);
    while (!stop_) {
      int timeout_ms = 20;
      if (!queue_.empty()) {
        const auto wait =
            std::chrono::duration_cast<std::chrono::milliseconds>(queue_.top().due - Clock::now());
        timeout_ms = static_cast<int>(std::clamp<long long>(wait.count(), 0, 20));
      }
      poll(pfds.data(), pfds.size(), timeout_ms);
      for (std::size_t i = 0; i < fds_.size(); ++i) {
        if (!(pfds[i].revents & POLLIN)) continue;
        for (;;) {
          const ssize_t n = recv(fds_[i], buf.data(), buf.size(), 0);
          if (n <= 0) break;
          clear_udp_checksum(buf.data(), static_cast<std::size_t>(n));
          forward(i,
                  std::make_shared<const std::vector<std::uint8_t>>(buf.begin(), buf.begin() + n));
        }
      }
      const auto now = Clock::now();
      while (!queue_.empty() && queue_.top().due <= now) {
        const Frame& f = queue_.top();
        send(fds_[f.port], f.bytes->data(), f.bytes->size(), 0);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          ++counters_[f.port].delivered;
        }
        queue_.pop();
      }
    }
  }

  // A frame captured on a veth may carry a UDP checksum the kernel left for the NIC to fill
  // in (checksum offload); sent on as it is, the receiver would drop it. An IPv4 UDP checksum
  // of 0 means "none", which is always valid.
  static void clear_udp_checksum(std::uint8_t* f, std::size_t n) {
    if (n < 14 + 20 + 8 || f[12] != 0x08 || f[13] != 0x00) return;  // not IPv4
    const std::uint8_t* ip = f + 14;
    const std::size_t ihl = static_cast<std::size_t>(ip[0] & 0x0f) * 4;
    const bool first_fragment = ((ip[6] & 0x1f) | ip[7]) == 0;
    if (ip[9] != 17 || !first_fragment || n < 14 + ihl + 8) return;  // not UDP's header
    f[14 + ihl + 6] = 0;
    f[14 + ihl + 7] = 0;
  }

  void forward(std::size_t from, std::shared_ptr<const std::vector<std::uint8_t>> bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_[from].in;
    if (lose(links_[from])) {
      ++counters_[from].lost_in;
      return;
    }
    const auto up = hold(links_[from]);
    const auto now = Clock::now();
    for (std::size_t to = 0; to < fds_.size(); ++to) {
      if (to == from) continue;
      ++counters_[to].towards;
      if (lose(links_[to])) {
        ++counters_[to].lost_out;
        continue;
      }
      if (queue_.size() >= kLimit) {
        ++counters_[to].overflow;
        continue;
      }
      queue_.push({now + up + hold(links_[to]), to, bytes, order_++});
    }
    max_queue_ = std::max(max_queue_.load(), queue_.size());
  }

  std::vector<int> fds_;
  std::vector<LinkImpairment> links_;
  std::vector<Counters> counters_;
  mutable std::mutex mutex_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::priority_queue<Frame, std::vector<Frame>, std::greater<Frame>> queue_;
  std::uint64_t order_ = 0;
  std::atomic<std::size_t> max_queue_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class NetLab {
 public:
  // hosts[i] gets address 10.77.0.<i + 1>; impaired hosts get their link impaired.
  explicit NetLab(std::vector<std::string> hosts,
                  std::map<std::string, LinkImpairment> impaired = {})
      : hosts_(std::move(hosts)), prefix_("tacit" + std::to_string(getpid()) + "_") {
    remove_stale();
    try {
      build(impaired);
    } catch (...) {
      teardown();
      throw;
    }
  }
  ~NetLab() { teardown(); }
  NetLab(const NetLab&) = delete;
  NetLab& operator=(const NetLab&) = delete;

  // Why this machine cannot make such a network (empty: it can).
  static std::string unavailable() {
    if (geteuid() != 0) return "needs root (network namespaces)";
    if (run_quiet("ip netns list") != 0) return "no 'ip netns' (iproute2)";
    return {};
  }

  std::string ns(const std::string& host) const { return prefix_ + host; }
  std::string address(const std::string& host) const {
    for (std::size_t i = 0; i < hosts_.size(); ++i) {
      if (hosts_[i] == host) return "10.77.0." + std::to_string(i + 1);
    }
    throw std::runtime_error("netlab: no host " + host);
  }
  // argv prefix that runs a command on `host`.
  std::vector<std::string> on(const std::string& host) const {
    return {"ip", "netns", "exec", ns(host)};
  }
  // "netem", "userspace link emulator" or "bridge" (no impairment).
  const std::string& link_mode() const { return mode_; }
  LinkEmulator* emulator() { return emulator_.get(); }
  // Frames the switch sent towards `host` (its veth's tx counter in the switch namespace).
  long long frames_to(const std::string& host) const {
    const std::string command = "ip netns exec " + switch_ns() + " cat /sys/class/net/" +
                                port(host) + "/statistics/tx_packets 2>/dev/null";
    FILE* f = popen(command.c_str(), "r");
    long long n = -1;
    if (f) {
      if (std::fscanf(f, "%lld", &n) != 1) n = -1;
      pclose(f);
    }
    return n;
  }

 private:
  std::string switch_ns() const { return prefix_ + "sw"; }
  std::string port(const std::string& host) const { return "p_" + host; }

  void build(const std::map<std::string, LinkImpairment>& impaired) {
    run_or_throw("ip netns add " + switch_ns());
    created_.push_back(switch_ns());
    run_or_throw("ip -n " + switch_ns() + " link set lo up");
    for (std::size_t i = 0; i < hosts_.size(); ++i) {
      const std::string host = ns(hosts_[i]);
      run_or_throw("ip netns add " + host);
      created_.push_back(host);
      run_or_throw("ip -n " + switch_ns() + " link add " + port(hosts_[i]) +
                   " type veth peer name eth0 netns " + host);
      run_or_throw("ip -n " + host + " link set lo up");
      run_or_throw("ip -n " + host + " addr add " + address(hosts_[i]) + "/24 dev eth0");
      run_or_throw("ip -n " + host + " link set eth0 up");
      // Multicast (simple discovery) leaves by the one real interface.
      run_or_throw("ip -n " + host + " route add 224.0.0.0/4 dev eth0");
      run_quiet("ip netns exec " + switch_ns() + " sysctl -qw net.ipv6.conf." + port(hosts_[i]) +
                ".disable_ipv6=1");
      run_or_throw("ip -n " + switch_ns() + " link set " + port(hosts_[i]) + " up");
    }
    bool any = false;
    for (const auto& [h, l] : impaired) any = any || l.any();
    if (any && netem_works(impaired)) {
      mode_ = "netem";
    } else if (any) {
      mode_ = "userspace link emulator";
      std::vector<std::string> ports;
      std::vector<LinkImpairment> links;
      for (const auto& h : hosts_) {
        ports.push_back(port(h));
        const auto it = impaired.find(h);
        links.push_back(it == impaired.end() ? LinkImpairment{} : it->second);
      }
      emulator_ = std::make_unique<LinkEmulator>(switch_ns(), ports, links, getpid());
      return;
    } else {
      mode_ = "bridge";
    }
    run_or_throw("ip -n " + switch_ns() + " link add br0 type bridge");
    run_or_throw("ip -n " + switch_ns() + " link set br0 up");
    for (const auto& h : hosts_) {
      run_or_throw("ip -n " + switch_ns() + " link set " + port(h) + " master br0");
    }
  }

  // netem on both ends of every impaired link; false (nothing left set) when the kernel has
  // no netem.
  bool netem_works(const std::map<std::string, LinkImpairment>& impaired) {
    for (const auto& [h, l] : impaired) {
      if (!l.any()) continue;
      char args[160];
      std::snprintf(args, sizeof args, "netem loss %.3f%% delay %.3fms %.3fms", 100 * l.loss,
                    l.delay_ms, l.jitter_ms);
      if (run_quiet("tc -n " + ns(h) + " qdisc add dev eth0 root " + args) != 0) return false;
      if (run_quiet("tc -n " + switch_ns() + " qdisc add dev " + port(h) + " root " + args) != 0) {
        run_quiet("tc -n " + ns(h) + " qdisc del dev eth0 root");
        return false;
      }
    }
    return true;
  }

  void teardown() {
    emulator_.reset();
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) run_quiet("ip netns del " + *it);
    created_.clear();
  }

  // Namespaces of earlier test processes that are gone (killed by a timeout, say).
  static void remove_stale() {
    std::error_code ec;
    for (const auto& d : std::filesystem::directory_iterator("/run/netns", ec)) {
      const std::string name = d.path().filename();
      if (name.rfind("tacit", 0) != 0) continue;
      const auto us = name.find('_');
      if (us == std::string::npos) continue;
      const std::string pid = name.substr(5, us - 5);
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      if (kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) {
        run_quiet("ip netns del " + name);
      }
    }
  }

  std::vector<std::string> hosts_;
  std::string prefix_;
  std::string mode_;
  std::vector<std::string> created_;
  std::unique_ptr<LinkEmulator> emulator_;
};

}  // namespace tacit::testing
