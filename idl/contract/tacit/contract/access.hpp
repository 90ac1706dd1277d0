#pragma once
// Who may write and read which topic: the DDS Security access policy of Tacit, derived
// from the topic table (topics.hpp), so no topic name is written here again. It knows
// nothing of DDS; `tacit-access` prints it as the governance and permissions documents
// that deploy/security/init.sh signs.
//
// Identities (one per participant, one certificate each):
//   sim           the sim bridge (or a robot bridge): sensing, truth, game state
//   agent_<id>    robot <id>'s agent: its own command, pose, status, particles, training
//                 samples
//   teleop_<id>   robot <id>'s teleop and recorder: its own teleop topic only
//   viewer        reads what a viewer shows; writes nothing
//   eval          the evaluation: resets and stops the sim over sim/control
// On team/pose, agent/status and agent/particles (shared, keyed by robot) a writer
// publishes in the partition named after its robot (topics.hpp, robot_partition), and an
// agent's permission names that partition only.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tacit::contract {

enum class Role { kSim, kAgent, kTeleop, kViewer, kEval };

struct Identity {
  Role role = Role::kSim;
  std::string robot;         // agents and teleops only
  std::string name() const;  // "sim", "agent_r1", ...
};

// "agent_r1" -> {kAgent, "r1"}; nullopt for anything else.
std::optional<Identity> parse_identity(std::string_view name);

// Every identity a team of these robots needs: sim, viewer, eval, then agent_<id> and
// teleop_<id> for each robot.
std::vector<Identity> team_identities(const std::vector<std::string>& robots);

// One allowed topic, with the partition the endpoint must be in: "" none, "*" any (readers
// of partitioned topics), else a robot id.
struct TopicPermission {
  std::string topic;  // a topic name or fnmatch pattern ("robot/*/cmd")
  std::string partition;
  bool operator==(const TopicPermission&) const = default;
};

struct Grant {
  Identity identity;
  std::vector<TopicPermission> publish;
  std::vector<TopicPermission> subscribe;
};

Grant grant_for(const Identity& identity);

// X.509 subject of an identity's certificate, RFC 2253 order: "CN=agent_r1,O=Tacit".
std::string subject_name(const Identity& identity);
// The same subject as `openssl req -subj` takes it: "/O=Tacit/CN=agent_r1".
std::string openssl_subject(const Identity& identity);
// True for "YYYY-MM-DDTHH:MM:SS", the validity format of the permissions document.
bool valid_permissions_date(std::string_view date);

// The documents (XML, unsigned). Dates are "YYYY-MM-DDTHH:MM:SS" (UTC).
std::string governance_xml();
std::string permissions_xml(const Grant& grant, const std::string& not_before,
                            const std::string& not_after);

}  // namespace tacit::contract
