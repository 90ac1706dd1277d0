#include "tacit/contract/access.hpp"

#include <map>
#include <sstream>

#include "tacit/contract/topics.hpp"

namespace tacit::contract {

namespace {

// Who writes and who reads each topic of the table. Agents and teleops are bound to their
// own robot; the other roles serve the whole team.
struct TopicRule {
  std::string_view pattern;
  bool robot_partition;
  std::vector<Role> writers;
  std::vector<Role> readers;
};

template <typename T>
TopicRule rule(const T& topic, std::vector<Role> writers, std::vector<Role> readers) {
  return {topic.pattern, topic.robot_partition, std::move(writers), std::move(readers)};
}

const std::vector<TopicRule>& rules() {
  using enum Role;
  static const std::vector<TopicRule> table = {
      rule(topics::kSensing, {kSim}, {kAgent, kViewer}),
      rule(topics::kCommand, {kAgent}, {kSim}),
      rule(topics::kTeleop, {kTeleop}, {kAgent}),
      rule(topics::kTrainingSample, {kAgent}, {kTeleop}),
      rule(topics::kTeamPose, {kAgent}, {kAgent, kSim, kViewer}),
      rule(topics::kAgentStatus, {kAgent}, {kAgent, kSim, kViewer}),
      rule(topics::kParticles, {kAgent}, {kViewer}),
      rule(topics::kSimTruth, {kSim}, {kTeleop, kViewer, kEval}),
      rule(topics::kGameState, {kSim}, {kAgent, kTeleop, kViewer, kEval}),
      rule(topics::kSimControl, {kEval}, {kSim}),
  };
  return table;
}

bool robot_bound(Role r) { return r == Role::kAgent || r == Role::kTeleop; }

bool has(const std::vector<Role>& roles, Role r) {
  for (const Role x : roles) {
    if (x == r) return true;
  }
  return false;
}

std::string replace_robot(std::string_view pattern, std::string_view robot) {
  std::string name(pattern);
  const auto at = name.find("{robot}");
  if (at != std::string::npos) name.replace(at, 7, robot);
  return name;
}

TopicPermission permission(const TopicRule& r, const Identity& id, bool writing) {
  const bool bound = robot_bound(id.role);
  TopicPermission p;
  p.topic = replace_robot(r.pattern, bound ? std::string_view(id.robot) : "*");
  if (r.robot_partition) p.partition = (writing && bound) ? id.robot : "*";
  return p;
}

constexpr const char* kRoleNames[] = {"sim", "agent", "teleop", "viewer", "eval"};

// One <allow_rule> per partition: Fast DDS checks an endpoint's partitions against every
// criterion of the first rule that names its topic, so a rule must hold one partition only.
void write_rules(std::ostringstream& out, const Grant& g) {
  std::map<std::string, std::pair<std::vector<std::string>, std::vector<std::string>>> by_part;
  for (const auto& p : g.publish) by_part[p.partition].first.push_back(p.topic);
  for (const auto& p : g.subscribe) by_part[p.partition].second.push_back(p.topic);
  auto criteria = [&](const char* tag, const std::vector<std::string>& topics,
                      const std::string& partition) {
    if (topics.empty()) return;
    out << "        <" << tag << ">\n          <topics>\n";
    for (const auto& t : topics) out << "            <topic>" << t << "</topic>\n";
    out << "          </topics>\n";
    if (!partition.empty()) {
      out << "          <partitions><partition>" << partition << "</partition></partitions>\n";
    }
    out << "        </" << tag << ">\n";
  };
  for (const auto& [partition, lists] : by_part) {
    out << "      <allow_rule>\n"
        << "        <domains><id_range><min>0</min><max>232</max></id_range></domains>\n";
    criteria("publish", lists.first, partition);
    criteria("subscribe", lists.second, partition);
    out << "      </allow_rule>\n";
  }
}

}  // namespace

std::string Identity::name() const {
  const std::string role_name = kRoleNames[static_cast<int>(role)];
  return robot_bound(role) ? role_name + "_" + robot : role_name;
}

std::optional<Identity> parse_identity(std::string_view name) {
  for (int i = 0; i < 5; ++i) {
    const Role role = static_cast<Role>(i);
    const std::string_view role_name = kRoleNames[i];
    if (!robot_bound(role)) {
      if (name == role_name) return Identity{role, {}};
      continue;
    }
    if (name.size() > role_name.size() + 1 && name.substr(0, role_name.size()) == role_name &&
        name[role_name.size()] == '_') {
      const std::string robot(name.substr(role_name.size() + 1));
      if (valid_robot_id(robot)) return Identity{role, robot};
    }
  }
  return std::nullopt;
}

std::vector<Identity> team_identities(const std::vector<std::string>& robots) {
  std::vector<Identity> out = {{Role::kSim, {}}, {Role::kViewer, {}}, {Role::kEval, {}}};
  for (const auto& r : robots) {
    out.push_back({Role::kAgent, r});
    out.push_back({Role::kTeleop, r});
  }
  return out;
}

Grant grant_for(const Identity& identity) {
  Grant g{identity, {}, {}};
  for (const TopicRule& r : rules()) {
    if (has(r.writers, identity.role)) g.publish.push_back(permission(r, identity, true));
    if (has(r.readers, identity.role)) g.subscribe.push_back(permission(r, identity, false));
  }
  return g;
}

std::string subject_name(const Identity& identity) { return "CN=" + identity.name() + ",O=Tacit"; }

std::string openssl_subject(const Identity& identity) { return "/O=Tacit/CN=" + identity.name(); }

bool valid_permissions_date(std::string_view d) {
  constexpr std::string_view shape = "dddd-dd-ddTdd:dd:dd";
  if (d.size() != shape.size()) return false;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const bool ok = shape[i] == 'd' ? (d[i] >= '0' && d[i] <= '9') : d[i] == shape[i];
    if (!ok) return false;
  }
  return true;
}

std::string governance_xml() {
  // Element order is the one Fast DDS's parser expects.
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Tacit DDS Security governance (generated by tacit-access; sign, do not edit).
     Only authenticated participants join; discovery and liveliness are encrypted;
     every topic needs a permission to write or read it; payloads are encrypted and
     authenticated with AES-GCM, submessages signed with GMAC. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const Grant& grant, const std::string& not_before,
                            const std::string& not_after) {
  std::ostringstream out;
  out << R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Tacit DDS Security permissions of )"
      << grant.identity.name() << R"( (generated by tacit-access; sign, do not edit). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")"
      << grant.identity.name() << R"(">
      <subject_name>)"
      << subject_name(grant.identity) << R"(</subject_name>
      <validity><not_before>)"
      << not_before << "</not_before><not_after>" << not_after << R"(</not_after></validity>
)";
  write_rules(out, grant);
  out << R"(      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
  return out.str();
}

}  // namespace tacit::contract
