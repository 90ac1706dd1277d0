#include "tacit/contract/dds.hpp"

#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/TransportInterface.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "tacit/config.hpp"
#include "tacit/contract/security.hpp"

namespace tacit::contract {

namespace {
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return (v && *v) ? std::string(v) : fallback;
}

// The loopback UDP transport of a profile whose user data goes over shared memory only: it
// carries discovery (small messages) and nothing else, so it need not cap the participant's
// message size. Fast DDS 2.9 sizes every writer's messages by the smallest max_message_size()
// of the participant's transports (UDP: 65500 bytes), so each 100 KB camera image crossed
// shared memory as two fragments: two sends, two listener wake-ups and a reassembly per reader.
// Reporting the shared-memory limit here keeps an image in one message. The transport it
// creates is an ordinary UDPv4 one (its own checks still use the 65500-byte field).
struct DiscoveryOnlyUdpDescriptor : eprosima::fastdds::rtps::UDPv4TransportDescriptor {
  DiscoveryOnlyUdpDescriptor(const eprosima::fastdds::rtps::UDPv4TransportDescriptor& udp,
                             std::uint32_t reported_max_message_size)
      : UDPv4TransportDescriptor(udp), reported_max_message_size_(reported_max_message_size) {}
  std::uint32_t max_message_size() const override { return reported_max_message_size_; }

 private:
  std::uint32_t reported_max_message_size_;
};

// A profile with the property tacit.user_data_transport = shm (tacit_localhost) carries user
// data over its shared-memory transport only; discovery stays on the profile's UDP locators.
// Left to itself, Fast DDS 2.9 announces a default unicast locator for every transport and a
// writer sends each sample on all of them: each camera image then went to every reader twice,
// once through shared memory and once as UDP fragments through the loopback stack.
// Fast DDS starts every participant profile from the default one (tacit_localhost), so the
// multi-host profiles inherit the property: without a shared-memory transport it is moot.
void apply_user_data_transport(dds::DomainParticipantQos& qos, const std::string& profile) {
  const std::string* wanted = eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(
      qos.properties(), "tacit.user_data_transport");
  if (!wanted) return;
  if (*wanted != "shm") {
    throw DdsError("profile '" + profile + "': tacit.user_data_transport '" + *wanted +
                   "': the only value is shm");
  }
  auto& locators = qos.wire_protocol().default_unicast_locator_list;
  if (!locators.empty() || qos.transport().use_builtin_transports) return;
  for (const auto& descriptor : qos.transport().user_transports) {
    const auto shm =
        std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(
            descriptor);
    if (!shm) continue;
    // The transport's own default locator (this host's); port 0: the participant picks it as
    // for any default locator.
    const std::unique_ptr<eprosima::fastdds::rtps::TransportInterface> transport(
        shm->create_transport());
    if (!transport || !transport->getDefaultUnicastLocators(locators, 0) || locators.empty()) {
      throw DdsError("profile '" + profile + "': no shared-memory locator for user data");
    }
    for (auto& other : qos.transport().user_transports) {
      const auto udp =
          std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(other);
      if (udp) other = std::make_shared<DiscoveryOnlyUdpDescriptor>(*udp, shm->max_message_size());
    }
    return;
  }
}

std::atomic<bool> g_shutdown{false};
std::atomic<void (*)() noexcept> g_last_resort_hook{nullptr};
std::mutex g_waiters_mutex;
std::set<DataWaiter*> g_waiters;
std::set<const PublicationMatches*> g_matches;  // under g_waiters_mutex too

void wake_all_waiters() {
  std::lock_guard<std::mutex> lock(g_waiters_mutex);
  for (DataWaiter* w : g_waiters) w->wake();
  for (const PublicationMatches* m : g_matches) m->wake();
}
}  // namespace

void WriterPartitions::set(const dds::InstanceHandle_t& writer,
                           std::vector<std::string> partitions) {
  std::lock_guard<std::mutex> lock(mutex_);
  partitions_[writer] = std::move(partitions);
}

void WriterPartitions::erase(const dds::InstanceHandle_t& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  partitions_.erase(writer);
}

bool WriterPartitions::speaks_for(const dds::InstanceHandle_t& writer,
                                  const std::string& robot) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = partitions_.find(writer);
  return it != partitions_.end() && it->second.size() == 1 && it->second.front() == robot;
}

// Fast DDS reports a remote writer here before it matches any local reader, so a sample
// never arrives from a writer whose partitions are unknown.
class Participant::DiscoveryListener : public dds::DomainParticipantListener {
 public:
  explicit DiscoveryListener(WriterPartitions& partitions) : partitions_(partitions) {}
  void on_publisher_discovery(dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
    const dds::InstanceHandle_t handle(info.info.guid());
    if (info.status == Status::DISCOVERED_WRITER || info.status == Status::CHANGED_QOS_WRITER) {
      std::vector<std::string> names;
      for (const auto& p : info.info.m_qos.m_partition) names.emplace_back(p.name());
      partitions_.set(handle, std::move(names));
    } else {
      partitions_.erase(handle);
    }
  }

 private:
  WriterPartitions& partitions_;
};

Participant::Participant(const ParticipantOptions& options) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const std::string file =
      options.profiles_file.empty()
          ? env_or("TACIT_DDS_PROFILES", tacit::shipped_path("dds/tacit_profiles.xml"))
          : options.profiles_file;
  static std::mutex load_mutex;
  static std::set<std::string> loaded;
  {
    std::lock_guard<std::mutex> lock(load_mutex);
    if (!loaded.count(file)) {
      if (factory->load_XML_profiles_file(file) != ReturnCode::RETCODE_OK) {
        throw DdsError(file + ": cannot load the DDS XML profiles");
      }
      loaded.insert(file);
    }
  }
  profile_ =
      options.profile.empty() ? env_or("TACIT_DDS_PROFILE", "tacit_localhost") : options.profile;
  domain_id_ = options.domain_id >= 0 ? options.domain_id
                                      : std::atoi(env_or("TACIT_DOMAIN_ID", "0").c_str());
  if (domain_id_ < 0 || domain_id_ > 232) {
    throw DdsError("TACIT_DOMAIN_ID must be in [0, 232], got " + std::to_string(domain_id_));
  }
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile_, qos) != ReturnCode::RETCODE_OK) {
    throw DdsError(file + ": no participant profile named '" + profile_ + "'");
  }
  // A discovery-server client (tacit_multihost): the servers' addresses come from the
  // environment, never from the profile, so the same file serves every network.
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  if (discovery.discoveryProtocol == eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT) {
    const std::string servers = env_or("TACIT_DISCOVERY_SERVER", "");
    if (servers.empty()) {
      throw DdsError("profile '" + profile_ +
                     "' is a discovery-server client: set TACIT_DISCOVERY_SERVER=<ip>:<port>");
    }
    discovery.m_DiscoveryServers.clear();
    if (!eprosima::fastdds::rtps::load_environment_server_info(servers,
                                                               discovery.m_DiscoveryServers)) {
      throw DdsError("TACIT_DISCOVERY_SERVER='" + servers +
                     "': expected <ip>:<port>[;<ip>:<port>...]");
    }
  }
  apply_user_data_transport(qos, profile_);
  qos.name(options.name);
  const std::string security_dir =
      options.security_dir.empty() ? env_or("TACIT_SECURITY_DIR", "") : options.security_dir;
  if (!security_dir.empty()) {
    if (const auto missing = missing_security_plugins(); !missing.empty()) {
      std::string names;
      for (const auto& m : missing) names += (names.empty() ? "" : ", ") + m;
      throw DdsError("DDS Security is on (" + security_dir +
                     ") but this Fast DDS library lacks the builtin plugin(s) " + names +
                     " (it was built without security; Debian's libfastrtps2.9 has them)");
    }
    identity_ = options.identity.empty()
                    ? env_or("TACIT_SECURITY_IDENTITY", default_identity(options.name))
                    : options.identity;
    add_security_properties(security_files(security_dir, identity_), qos);
    secure_ = true;
  }
  listener_ = std::make_unique<DiscoveryListener>(writer_partitions_);
  participant_ = factory->create_participant(static_cast<dds::DomainId_t>(domain_id_), qos,
                                             listener_.get(), dds::StatusMask::none());
  if (!participant_) {
    throw DdsError("cannot create the DDS participant '" + options.name + "'" +
                   (secure_
                        ? " with DDS Security identity '" + identity_ + "' from " + security_dir +
                              " (Fast DDS says why above: a certificate, key, governance or "
                              "permissions file it could not verify)"
                        : std::string()));
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  dds::SubscriberQos any = dds::SUBSCRIBER_QOS_DEFAULT;
  any.partition().push_back("");   // writers in no partition: matched, then rejected per sample
  any.partition().push_back("*");  // every robot's partition
  any_partition_subscriber_ = participant_->create_subscriber(any);
  if (!publisher_ || !subscriber_ || !any_partition_subscriber_) {
    throw DdsError("cannot create the DDS publisher/subscriber");
  }
  spdlog::debug("DDS participant '{}' on domain {} with profile '{}'{}", options.name, domain_id_,
                profile_, secure_ ? ", secure as " + identity_ : std::string());
}

Participant::~Participant() {
  if (participant_) {
    participant_->delete_contained_entities();
    participant_->set_listener(nullptr);
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

dds::Publisher* Participant::publisher_in(const std::string& partition) {
  if (partition.empty()) return publisher_;
  if (auto it = partition_publishers_.find(partition); it != partition_publishers_.end()) {
    return it->second;
  }
  dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
  qos.partition().push_back(partition.c_str());
  dds::Publisher* p = participant_->create_publisher(qos);
  if (!p) throw DdsError("cannot create a DDS publisher in partition " + partition);
  partition_publishers_.emplace(partition, p);
  return p;
}

dds::Topic* Participant::find_or_create_topic(const std::string& name, dds::TypeSupport type) {
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  if (!participant_->find_type(type.get_type_name())) {
    if (type.register_type(participant_) != ReturnCode::RETCODE_OK) {
      throw DdsError("cannot register DDS type " + type.get_type_name());
    }
  }
  dds::Topic* topic =
      participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (!topic) throw DdsError("cannot create DDS topic " + name);
  topics_.emplace(name, topic);
  return topic;
}

PublicationMatches::PublicationMatches() {
  std::lock_guard<std::mutex> lock(g_waiters_mutex);
  g_matches.insert(this);
}

PublicationMatches::~PublicationMatches() {
  std::lock_guard<std::mutex> lock(g_waiters_mutex);
  g_matches.erase(this);
}

void PublicationMatches::wake() const {
  // Taking the lock orders the wake after a waiter's check of shutdown_requested(), so the
  // notification cannot fall between its check and its sleep.
  { std::lock_guard<std::mutex> lock(mutex_); }
  changed_.notify_all();
}

void PublicationMatches::on_publication_matched(dds::DataWriter* /*writer*/,
                                                const dds::PublicationMatchedStatus& status) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    current_ = status.current_count;
  }
  changed_.notify_all();
}

bool PublicationMatches::wait_for_reader(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [this] {
    return current_ > 0 || shutdown_requested();
  }) && current_ > 0;
}

std::pair<dds::DataWriter*, const PublicationMatches*> Participant::make_writer(
    dds::Topic* topic, std::string_view profile, const std::string& partition) {
  dds::Publisher* publisher = publisher_in(partition);
  auto matches = std::make_unique<PublicationMatches>();
  dds::DataWriter* w = publisher->create_datawriter_with_profile(
      topic, std::string(profile), matches.get(), dds::StatusMask::publication_matched());
  if (!w) {
    throw DdsError("cannot create a writer on " + topic->get_name() +
                   (partition.empty() ? "" : " in partition " + partition) + " with profile " +
                   std::string(profile) +
                   (secure_ ? " (DDS Security: may identity '" + identity_ +
                                  "' write it? Permissions signed before a topic was added need "
                                  "deploy/tacit security init again)"
                            : ""));
  }
  // Our own writers are not discovered: readers of this participant learn their partition
  // here.
  std::vector<std::string> partitions;
  if (!partition.empty()) partitions.push_back(partition);
  writer_partitions_.set(dds::InstanceHandle_t(w->guid()), std::move(partitions));
  publication_matches_.push_back(std::move(matches));
  return {w, publication_matches_.back().get()};
}

dds::DataReader* Participant::make_reader(dds::Topic* topic, std::string_view profile,
                                          bool any_partition) {
  dds::Subscriber* subscriber = any_partition ? any_partition_subscriber_ : subscriber_;
  dds::DataReader* r = subscriber->create_datareader_with_profile(topic, std::string(profile));
  if (!r) {
    throw DdsError("cannot create a reader on " + topic->get_name() + " with profile " +
                   std::string(profile) +
                   (secure_ ? " (DDS Security: may identity '" + identity_ +
                                  "' read it? Permissions signed before a topic was added need "
                                  "deploy/tacit security init again)"
                            : ""));
  }
  return r;
}

DataWaiter::DataWaiter() {
  waitset_.attach_condition(guard_);
  std::lock_guard<std::mutex> lock(g_waiters_mutex);
  g_waiters.insert(this);
}

DataWaiter::~DataWaiter() {
  std::lock_guard<std::mutex> lock(g_waiters_mutex);
  g_waiters.erase(this);
}

void DataWaiter::attach_raw(dds::DataReader* reader) {
  if (!reader) return;
  auto& cond = reader->get_statuscondition();
  cond.set_enabled_statuses(dds::StatusMask::data_available());
  waitset_.attach_condition(cond);
}

void DataWaiter::wake_on_data_raw(dds::DataReader* reader, bool wake) {
  if (!reader) return;
  reader->get_statuscondition().set_enabled_statuses(wake ? dds::StatusMask::data_available()
                                                          : dds::StatusMask::none());
}

bool DataWaiter::wait(std::chrono::microseconds timeout) {
  dds::ConditionSeq active;
  const auto us = timeout.count();
  const eprosima::fastrtps::Duration_t duration(static_cast<int32_t>(us / 1000000),
                                                static_cast<uint32_t>((us % 1000000) * 1000));
  const ReturnCode rc = waitset_.wait(active, duration);
  if (guard_.get_trigger_value()) guard_.set_trigger_value(false);
  return rc == ReturnCode::RETCODE_OK;
}

void DataWaiter::wake() { guard_.set_trigger_value(true); }

void install_shutdown_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    // The terminal closed, or `kill -HUP`: leave cleanly as well, unless SIGHUP is ignored
    // (`nohup`): a blocked signal is still queued for sigwait though ignored, and a run
    // started with nohup must outlive the session that started it.
    struct sigaction hup {};
    if (sigaction(SIGHUP, nullptr, &hup) == 0 && hup.sa_handler != SIG_IGN) sigaddset(&set, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set]() mutable {
      int sig = 0;
      while (sigwait(&set, &sig) == 0) {
        if (shutdown_requested()) {  // a second signal: leave now
          if (auto hook = g_last_resort_hook.load()) hook();
          std::_Exit(128 + sig);
        }
        spdlog::info("signal {}: shutting down", sig);
        request_shutdown();
      }
    }).detach();
  });
}

void set_last_resort_hook(void (*hook)() noexcept) { g_last_resort_hook.store(hook); }

bool shutdown_requested() { return g_shutdown.load(std::memory_order_relaxed); }

void request_shutdown() {
  g_shutdown.store(true);
  wake_all_waiters();
}

}  // namespace tacit::contract
