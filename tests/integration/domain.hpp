#pragma once
// A DDS domain for one integration run that no other run on this machine uses meanwhile.
// ctest runs tests in parallel, and several checkouts may run their suites at once; a domain
// from the pid alone (20 + pid % 200) met another test's now and then, which then got its
// resets, commands and poses (a sim ended an episode on another test's reset). Each domain
// has a lock file in the temp directory; a run holds its lock until the process exits (its
// launcher's processes may outlive the test object by a little).

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace tacit::testing {

// Domains 20-219 (deploy/tacit eval and train take one of 120-219 through these same lock
// files, after checking that no participant holds its ports).
// `spread` offsets the first one tried, so tests of one kind start apart.
inline int claim_domain(int spread = 0) {
  constexpr int kFirst = 20, kCount = 200;
  const auto dir = std::filesystem::temp_directory_path() / "tacit_test_domains";
  std::filesystem::create_directories(dir);
  const int start = static_cast<int>((getpid() + spread) % kCount);
  for (int k = 0; k < kCount; ++k) {
    const int domain = kFirst + (start + k) % kCount;
    const std::string path = (dir / (std::to_string(domain) + ".lock")).string();
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) throw std::runtime_error(path + ": " + std::strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return domain;  // held (fd open) until exit
    close(fd);
  }
  throw std::runtime_error("no free DDS domain in 20-219 for this test");
}

}  // namespace tacit::testing
