#include "tacit/contract/security.hpp"

#include <dlfcn.h>

#include <filesystem>

#include "tacit/contract/dds.hpp"

namespace tacit::contract {

namespace {

// One symbol of each builtin plugin's implementation in libfastrtps (Fast DDS 2.x ABI). A
// Fast DDS built without security has none of them, and would silently ignore the
// dds.sec.* properties: a participant would come up unprotected.
struct Plugin {
  const char* name;
  const char* symbol;
};
constexpr Plugin kPlugins[] = {
    {"builtin.PKI-DH",
     "_ZN8eprosima8fastrtps4rtps8security5PKIDH23validate_local_identityEPPNS2_6HandleERNS1_"
     "6GUID_tEjRKNS1_25RTPSParticipantAttributesERKS7_RNS2_17SecurityExceptionE"},
    {"builtin.Access-Permissions",
     "_ZN8eprosima8fastrtps4rtps8security11Permissions23check_create_datawriterERKNS2_"
     "6HandleEjRKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKSt6vectorISC_SaISC_"
     "EERNS2_17SecurityExceptionE"},
    {"builtin.AES-GCM-GMAC", "_ZN8eprosima8fastrtps4rtps8security10AESGCMGMACC1Ev"},
};

std::string required_file(const std::filesystem::path& p, const std::string& what,
                          const std::string& hint) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    throw DdsError("DDS Security: " + p.string() + ": no " + what + " (" + hint + ")");
  }
  return std::filesystem::absolute(p).lexically_normal().string();
}

}  // namespace

SecurityFiles security_files(const std::string& dir, const std::string& identity) {
  const std::filesystem::path root(dir);
  std::error_code ec;
  if (!std::filesystem::is_directory(root, ec)) {
    throw DdsError("DDS Security: " + dir +
                   ": no such directory (make one with: deploy/tacit security init " + dir + ")");
  }
  const std::string init = "deploy/tacit security init " + dir;
  SecurityFiles f;
  f.dir = dir;
  f.identity = identity;
  f.ca = required_file(root / "ca.pem", "CA certificate", init);
  f.governance = required_file(root / "governance.p7s", "signed governance", init);
  const auto id = root / "identities" / identity;
  const std::string hint =
      "is '" + identity + "' an identity of this team? " + init + " --robots <ids> adds robots";
  f.certificate = required_file(id / "cert.pem", "identity certificate", hint);
  f.private_key = required_file(id / "key.pem", "identity private key", hint);
  f.permissions = required_file(id / "permissions.p7s", "signed permissions", hint);
  return f;
}

std::string default_identity(const std::string& participant_name) {
  constexpr std::string_view prefix = "tacit_";
  return participant_name.rfind(prefix, 0) == 0 ? participant_name.substr(prefix.size())
                                                : participant_name;
}

std::vector<std::string> missing_security_plugins() {
  std::vector<std::string> missing;
  for (const Plugin& p : kPlugins) {
    if (dlsym(RTLD_DEFAULT, p.symbol) == nullptr) missing.emplace_back(p.name);
  }
  return missing;
}

void add_security_properties(const SecurityFiles& f,
                             eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& props = qos.properties().properties();
  auto set = [&](const std::string& key, const std::string& value) {
    props.emplace_back(key, value);
  };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set(auth + "identity_ca", "file://" + f.ca);
  set(auth + "identity_certificate", "file://" + f.certificate);
  set(auth + "private_key", "file://" + f.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set(access + "permissions_ca", "file://" + f.ca);
  set(access + "governance", "file://" + f.governance);
  set(access + "permissions", "file://" + f.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace tacit::contract
