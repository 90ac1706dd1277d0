#pragma once
// One integration run of `deploy/tacit`: a domain of its own (from the pid, so parallel ctest
// jobs do not meet), a scratch directory named after the test, and the launcher.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "domain.hpp"
#include "process.hpp"

namespace tacit::testing {

inline int unique_domain() { return claim_domain(); }

struct LaunchRun {
  int domain = unique_domain();
  std::string dir = fresh_test_dir("tacit_it");
  std::map<std::string, std::string> env() const {
    return {{"TACIT_DOMAIN_ID", std::to_string(domain)}, {"TACIT_BUILD_DIR", build_dir()}};
  }
  std::string domain_entry() const { return "TACIT_DOMAIN_ID=" + std::to_string(domain); }
  std::unique_ptr<ChildProcess> launch(const std::string& scenario,
                                       std::vector<std::string> extra = {}) const {
    std::vector<std::string> argv = {deploy_dir() + "/tacit", "launch",
                                     deploy_dir() + "/scenarios/" + scenario};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return std::make_unique<ChildProcess>(argv, env(), dir + "/launch.log");
  }
  std::string log() const { return read_file(dir + "/launch.log"); }
};

}  // namespace tacit::testing
