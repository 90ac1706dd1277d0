#pragma once
// Starting and watching real processes from a test: each child gets its own process
// group (so a stuck child and its children can all be killed), its output goes to a log
// file, and the test can ask which processes carry a given environment entry.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace tacit::testing {

inline std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return (v && *v) ? v : fallback;
}
inline std::string deploy_dir() { return env_or("TACIT_DEPLOY_DIR", TACIT_TEST_DEPLOY_DIR); }
inline std::string build_dir() { return env_or("TACIT_BUILD_DIR", TACIT_TEST_BUILD_DIR); }

class ChildProcess {
 public:
  // `stdin_fd`: the child's standard input (e.g. a pseudo-terminal), else /dev/null.
  ChildProcess(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
               const std::string& log_path, int stdin_fd = -1) {
    std::vector<std::string> env_strings;
    for (char** e = environ; *e; ++e) {
      const std::string kv = *e;
      const auto key = kv.substr(0, kv.find('='));
      if (!env.count(key)) env_strings.push_back(kv);
    }
    for (const auto& [k, v] : env) env_strings.push_back(k + "=" + v);
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      // Tests run with signals at their defaults, whatever the runner did.
      sigset_t none;
      sigemptyset(&none);
      sigprocmask(SIG_SETMASK, &none, nullptr);
      const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
      }
      const int in = stdin_fd >= 0 ? stdin_fd : open("/dev/null", O_RDONLY);
      if (in >= 0) dup2(in, 0);
      std::vector<char*> args, envp;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      for (const auto& e : env_strings) envp.push_back(const_cast<char*>(e.c_str()));
      envp.push_back(nullptr);
      execvpe(args[0], args.data(), envp.data());
      _exit(127);
    }
    setpgid(pid_, pid_);
  }
  ~ChildProcess() {
    if (running()) {
      kill(-pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() {
    if (exit_code_) return false;
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      killed_by_signal_ = !WIFEXITED(status);
      return false;
    }
    return r == 0;
  }
  // The exit code, or nullopt if still running after `timeout` (then the test fails).
  std::optional<int> wait_for(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (running() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    running();
    return exit_code_;
  }
  void signal(int sig) { kill(pid_, sig); }
  // True when it ended by a signal's default action rather than by exiting itself.
  bool killed_by_signal() const { return killed_by_signal_; }

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  bool killed_by_signal_ = false;
};

// Pids of the processes whose environment contains `entry` ("KEY=value").
inline std::vector<pid_t> processes_with_env(const std::string& entry) {
  std::vector<pid_t> out;
  for (const auto& d : std::filesystem::directory_iterator("/proc")) {
    const std::string name = d.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(d.path() / "environ", std::ios::binary);
    if (!in) continue;
    std::string item;
    while (std::getline(in, item, '\0')) {
      if (item == entry) {
        out.push_back(static_cast<pid_t>(std::stoi(name)));
        break;
      }
    }
  }
  return out;
}

// The processes whose environment contains `entry` that are still there after `timeout`
// (every process must exit within 2 s of its launcher: the launcher may return while a child
// is still in its last milliseconds of exiting), as "pid cmdline" lines; empty when none.
inline std::string processes_left_with_env(
    const std::string& entry, std::chrono::milliseconds timeout = std::chrono::milliseconds(2000)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<pid_t> left = processes_with_env(entry);
  while (!left.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    left = processes_with_env(entry);
  }
  std::string out;
  for (const pid_t pid : left) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    out += std::to_string(pid) + " " + cmd + "\n";
  }
  return out;
}

// A fresh, empty directory for the running test's files and logs:
// <temp>/<prefix>_<pid>_<test name>.
inline std::string fresh_test_dir(const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "_" + std::to_string(getpid()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Packets sent so far on every interface but loopback.
inline std::map<std::string, long long> non_loopback_tx_packets() {
  std::map<std::string, long long> out;
  for (const auto& d : std::filesystem::directory_iterator("/sys/class/net")) {
    const std::string name = d.path().filename();
    if (name == "lo") continue;
    std::ifstream in(d.path() / "statistics" / "tx_packets");
    long long n = 0;
    if (in >> n) out[name] = n;
  }
  return out;
}

}  // namespace tacit::testing
