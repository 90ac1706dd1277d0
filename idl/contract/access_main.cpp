// tacit-access: prints Tacit's DDS Security policy (derived from the topic table) as the
// documents deploy/security/init.sh signs: identity names, certificate subjects, the
// governance and one permissions document per identity.

#include <spdlog/fmt/fmt.h>

#include <CLI/CLI.hpp>

#include "tacit/config.hpp"
#include "tacit/contract/access.hpp"
#include "tacit/contract/cli.hpp"
#include "tacit/contract/topics.hpp"

namespace {

using namespace tacit::contract;

std::optional<Identity> identity_or_fail(const std::string& name) {
  auto id = parse_identity(name);
  if (!id) {
    fmt::print(stderr,
               "tacit-access: --identity '{}': expected sim, viewer, eval, agent_<robot> or "
               "teleop_<robot>\n",
               name);
  }
  return id;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tacit-access: Tacit's DDS Security policy as governance and permissions XML"};
  app.require_subcommand(1);
  std::vector<std::string> robots;
  auto* identities = app.add_subcommand("identities", "print every identity a team needs");
  identities->add_option("--robots", robots, "robot ids")->delimiter(',')->required();
  std::string identity, not_before, not_after;
  auto* subject = app.add_subcommand("subject", "print an identity's certificate subject");
  subject->add_option("--identity", identity)->required();
  auto* ossl_subject =
      app.add_subcommand("openssl-subject", "the same subject in openssl -subj form");
  ossl_subject->add_option("--identity", identity)->required();
  app.add_subcommand("governance", "print the governance document");
  auto* permissions = app.add_subcommand("permissions", "print an identity's permissions");
  permissions->add_option("--identity", identity)->required();
  permissions->add_option("--not-before", not_before, "YYYY-MM-DDTHH:MM:SS (UTC)")->required();
  permissions->add_option("--not-after", not_after, "YYYY-MM-DDTHH:MM:SS (UTC)")->required();
  auto* grants = app.add_subcommand("grants", "print an identity's grant, one topic a line");
  grants->add_option("--identity", identity)->required();
  if (auto status = tacit::contract::cli::parse(app, argc, argv, "tacit-access")) return *status;

  for (const auto& r : robots) {
    if (!valid_robot_id(r)) {
      fmt::print(stderr, "tacit-access: --robots: '{}' must match [a-z0-9_]{{1,16}}\n", r);
      return tacit::kExitBadInput;
    }
  }
  if (app.got_subcommand(identities)) {
    for (const auto& id : team_identities(robots)) fmt::print("{}\n", id.name());
    return 0;
  }
  if (app.got_subcommand("governance")) {
    fmt::print("{}", governance_xml());
    return 0;
  }
  const auto id = identity_or_fail(identity);
  if (!id) return tacit::kExitBadInput;
  if (app.got_subcommand(subject)) {
    fmt::print("{}\n", subject_name(*id));
  } else if (app.got_subcommand(ossl_subject)) {
    fmt::print("{}\n", openssl_subject(*id));
  } else if (app.got_subcommand(permissions)) {
    for (const auto* d : {&not_before, &not_after}) {
      if (!valid_permissions_date(*d)) {
        fmt::print(stderr, "tacit-access: date '{}': expected YYYY-MM-DDTHH:MM:SS\n", *d);
        return tacit::kExitBadInput;
      }
    }
    fmt::print("{}", permissions_xml(grant_for(*id), not_before, not_after));
  } else {
    const Grant g = grant_for(*id);
    for (const auto& p : g.publish) {
      fmt::print("publish {}{}\n", p.topic, p.partition.empty() ? "" : " partition=" + p.partition);
    }
    for (const auto& p : g.subscribe) {
      fmt::print("subscribe {}{}\n", p.topic,
                 p.partition.empty() ? "" : " partition=" + p.partition);
    }
  }
  return 0;
}
