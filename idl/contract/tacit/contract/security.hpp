#pragma once
// DDS Security for a participant (Fast DDS builtin plugins: PKI-DH authentication,
// Access-Permissions access control, AES-GCM-GMAC cryptography). On when a security
// directory is given (ParticipantOptions::security_dir or TACIT_SECURITY_DIR), as made by
// `deploy/tacit security init`:
//   <dir>/ca.pem                                 the CA of identities and permissions
//   <dir>/governance.p7s                         signed governance
//   <dir>/identities/<name>/cert.pem, key.pem    the participant's identity
//   <dir>/identities/<name>/permissions.p7s      its signed permissions
// The identity <name> is ParticipantOptions::identity, else TACIT_SECURITY_IDENTITY, else
// the participant name without its "tacit_" prefix ("tacit_agent_r1" -> "agent_r1").

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tacit::contract {

struct SecurityFiles {
  std::string dir;
  std::string identity;
  std::string ca;
  std::string governance;
  std::string certificate;
  std::string private_key;
  std::string permissions;
};

// The files of `identity` in `dir` (made absolute); throws DdsError naming the first one
// that is missing.
SecurityFiles security_files(const std::string& dir, const std::string& identity);

// The identity a participant of this name uses when none is given.
std::string default_identity(const std::string& participant_name);

// Names of the builtin security plugins missing from the Fast DDS library this process
// runs with (empty when all three are there).
std::vector<std::string> missing_security_plugins();

// Turns DDS Security on in `qos` with these files.
void add_security_properties(const SecurityFiles& files,
                             eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace tacit::contract
