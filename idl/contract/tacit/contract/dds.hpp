#pragma once
// Thin Fast DDS helpers for the process shells: a participant made from the XML profiles,
// typed writers and readers made from the topic table, and a wait that wakes on data.
// Everything QoS comes from deploy/dds/tacit_profiles.xml.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tacit/contract/topics.hpp"
#include "tacit/contract/validate.hpp"

namespace tacit::contract {

namespace dds = eprosima::fastdds::dds;

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which participant profile and domain to use. Defaults: the localhost-only profile,
// domain from TACIT_DOMAIN_ID (else 0), profiles from TACIT_DDS_PROFILES (else the
// shipped deploy/dds/tacit_profiles.xml).
struct ParticipantOptions {
  std::string name = "tacit";
  std::string profile;        // empty: TACIT_DDS_PROFILE or "tacit_localhost"
  int domain_id = -1;         // <0: TACIT_DOMAIN_ID or 0
  std::string profiles_file;  // empty: TACIT_DDS_PROFILES or the shipped file
  // DDS Security (security.hpp): the directory made by `deploy/tacit security init`; empty:
  // TACIT_SECURITY_DIR, and when that is unset too, no security.
  std::string security_dir;
  std::string identity;  // empty: TACIT_SECURITY_IDENTITY or the name without "tacit_"
};

// The partitions of every writer this participant knows (from discovery, and its own), so a
// reader of a robot-partitioned topic can tell which robot a writer may speak for.
class WriterPartitions {
 public:
  void set(const dds::InstanceHandle_t& writer, std::vector<std::string> partitions);
  void erase(const dds::InstanceHandle_t& writer);
  // True when `writer` publishes in exactly one partition, named `robot`.
  bool speaks_for(const dds::InstanceHandle_t& writer, const std::string& robot) const;

 private:
  mutable std::mutex mutex_;
  std::map<dds::InstanceHandle_t, std::vector<std::string>> partitions_;
};

// The readers matched to one writer, counted from its publication-matched events, so a wait
// for a reader wakes the moment one matches. Given to the writer when it is made (it must see
// every event) and kept by the participant for the writer's life.
class PublicationMatches : public dds::DataWriterListener {
 public:
  PublicationMatches();  // registered so that a shutdown request ends its waits
  ~PublicationMatches() override;
  PublicationMatches(const PublicationMatches&) = delete;
  PublicationMatches& operator=(const PublicationMatches&) = delete;
  void on_publication_matched(dds::DataWriter* writer,
                              const dds::PublicationMatchedStatus& status) override;
  // False if no reader has matched within `timeout`, or shutdown was requested first.
  bool wait_for_reader(std::chrono::milliseconds timeout) const;
  void wake() const;  // a waiter re-checks (shutdown_requested())

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  int current_ = 0;
};

template <typename Msg>
class Writer {
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

 public:
  Writer() = default;
  Writer(dds::DataWriter* writer, const PublicationMatches* matches)
      : writer_(writer), matches_(matches) {}
  bool write(const Msg& sample) { return writer_ && writer_->write(const_cast<Msg*>(&sample)); }
  dds::DataWriter* raw() const { return writer_; }
  explicit operator bool() const { return writer_ != nullptr; }
  // Waits until every matched reader has acknowledged every sample written (reliable
  // writers), at most `timeout`; false if one has not.
  bool flush(std::chrono::milliseconds timeout) const {
    const auto ms = timeout.count();
    return writer_ && writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
                          static_cast<int32_t>(ms / 1000),
                          static_cast<uint32_t>((ms % 1000) * 1000000))) == ReturnCode::RETCODE_OK;
  }
  // Readers this writer has discovered and matched.
  int matched() const {
    dds::PublicationMatchedStatus st;
    return writer_ && writer_->get_publication_matched_status(st) == ReturnCode::RETCODE_OK
               ? st.current_count
               : 0;
  }
  // Waits until a reader has matched, at most `timeout` (a start-up wait: a sample written
  // before a reader matches a volatile writer never reaches it); false if none has, or if
  // shutdown was requested (Ctrl-C) meanwhile.
  bool wait_for_reader(std::chrono::milliseconds timeout) const {
    return matches_ && matches_->wait_for_reader(timeout);
  }

 private:
  dds::DataWriter* writer_ = nullptr;
  const PublicationMatches* matches_ = nullptr;
};

template <typename Msg>
class Reader {
 public:
  Reader() = default;
  // `bound`: for robot-partitioned topics, a sample counts only when its writer publishes
  // in the partition of the sample's robot_id.
  Reader(dds::DataReader* reader, const WriterPartitions* bound = nullptr)
      : reader_(reader), bound_(bound) {}

  // Takes every available sample; calls on_sample(const Msg&) for each valid one and
  // counts the invalid (non-finite, out-of-range, malformed, or from a writer that may not
  // speak for its robot) ones. Returns samples taken.
  template <typename F>
  int take(F&& on_sample) {
    return take(std::forward<F>(on_sample), [](const Msg&) {});
  }
  // The same; also calls on_rejected(const Msg&) for each invalid sample that came from a
  // writer allowed to speak for its robot (so the receiver can tell that robot answered,
  // without acting on what it said). Samples from other writers are only counted.
  template <typename F, typename R>
  int take(F&& on_sample, R&& on_rejected) {
    return take_each([&](Msg& m) { on_sample(static_cast<const Msg&>(m)); },
                     std::forward<R>(on_rejected));
  }
  // The same, but on_sample(Msg&) may take what a valid sample holds, e.g. by swapping it
  // with a spare sample of its own: a large sample (a camera image) then is not copied, and
  // the reader's scratch sample keeps the spare's buffers for the next one.
  template <typename F>
  int take_swappable(F&& on_sample) {
    return take_each(std::forward<F>(on_sample), [](const Msg&) {});
  }
  std::uint64_t rejected() const { return rejected_.load(std::memory_order_relaxed); }
  // Writers this reader has discovered and matched.
  int matched() const {
    dds::SubscriptionMatchedStatus st;
    return reader_ && reader_->get_subscription_matched_status(st) == ReturnCode::RETCODE_OK
               ? st.current_count
               : 0;
  }
  dds::DataReader* raw() const { return reader_; }
  explicit operator bool() const { return reader_ != nullptr; }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  template <typename F, typename R>
  int take_each(F&& on_sample, R&& on_rejected) {
    int n = 0;
    dds::SampleInfo info;
    while (reader_ && reader_->take_next_sample(&scratch_, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++n;
      const bool own = from_its_robot(info);
      if (!is_valid(scratch_) || !own) {
        rejected_.fetch_add(1, std::memory_order_relaxed);
        if (own) on_rejected(static_cast<const Msg&>(scratch_));
        continue;
      }
      on_sample(scratch_);
    }
    return n;
  }
  bool from_its_robot(const dds::SampleInfo& info) const {
    if constexpr (requires(const Msg& m) { m.robot_id(); }) {
      return !bound_ || bound_->speaks_for(info.publication_handle, scratch_.robot_id());
    } else {
      return true;
    }
  }
  dds::DataReader* reader_ = nullptr;
  const WriterPartitions* bound_ = nullptr;
  Msg scratch_{};
  std::atomic<std::uint64_t> rejected_{0};
};

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // On a robot-partitioned topic the writer publishes in `robot`'s partition (a writer made
  // without a robot is in none, and every Tacit reader rejects its samples).
  template <typename Msg, typename PubSub>
  Writer<Msg> writer(const Topic<Msg, PubSub>& topic, std::string_view robot = {}) {
    const std::string partition = topic.robot_partition ? std::string(robot) : std::string();
    const auto [writer, matches] =
        make_writer(topic_for(topic, robot), topic.writer_profile, partition);
    return Writer<Msg>(writer, matches);
  }
  template <typename Msg, typename PubSub>
  std::unique_ptr<Reader<Msg>> reader(const Topic<Msg, PubSub>& topic,
                                      std::string_view robot = {}) {
    return std::make_unique<Reader<Msg>>(
        make_reader(topic_for(topic, robot), topic.reader_profile, topic.robot_partition),
        topic.robot_partition ? &writer_partitions_ : nullptr);
  }

  // Deletes a reader this participant made (nothing is delivered to it any more).
  template <typename Msg>
  void close(std::unique_ptr<Reader<Msg>>& reader) {
    if (reader && reader->raw()) {
      const_cast<dds::Subscriber*>(reader->raw()->get_subscriber())
          ->delete_datareader(reader->raw());
    }
    reader.reset();
  }

  int domain_id() const { return domain_id_; }
  const std::string& profile() const { return profile_; }
  bool secure() const { return secure_; }
  const std::string& identity() const { return identity_; }  // secure participants only
  dds::DomainParticipant* raw() const { return participant_; }

 private:
  template <typename Msg, typename PubSub>
  dds::Topic* topic_for(const Topic<Msg, PubSub>& topic, std::string_view robot) {
    if ((topic.per_robot() || (topic.robot_partition && !robot.empty())) &&
        !valid_robot_id(robot)) {
      throw DdsError("invalid robot id '" + std::string(robot) + "' for topic " +
                     std::string(topic.pattern));
    }
    return find_or_create_topic(topic_name(topic, robot), dds::TypeSupport(new PubSub()));
  }
  dds::Topic* find_or_create_topic(const std::string& name, dds::TypeSupport type);
  std::pair<dds::DataWriter*, const PublicationMatches*> make_writer(dds::Topic* topic,
                                                                     std::string_view profile,
                                                                     const std::string& partition);
  dds::DataReader* make_reader(dds::Topic* topic, std::string_view profile, bool any_partition);
  dds::Publisher* publisher_in(const std::string& partition);

  class DiscoveryListener;
  std::unique_ptr<DiscoveryListener> listener_;
  WriterPartitions writer_partitions_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  dds::Subscriber* any_partition_subscriber_ = nullptr;  // readers of robot-partitioned topics
  std::map<std::string, dds::Publisher*> partition_publishers_;
  std::map<std::string, dds::Topic*> topics_;
  std::vector<std::unique_ptr<PublicationMatches>> publication_matches_;  // one a writer
  int domain_id_ = 0;
  std::string profile_;
  bool secure_ = false;
  std::string identity_;
};

// Blocks until one of the attached readers has data, wake() is called, or the timeout.
class DataWaiter {
 public:
  DataWaiter();
  ~DataWaiter();
  template <typename Msg>
  void attach(const Reader<Msg>& reader) {
    attach_raw(reader.raw());
  }
  // Whether data on an attached reader wakes wait() (on by default). Off, the reader stays
  // attached and its samples wait in its history; turned on again, data already there wakes
  // the next wait() at once.
  template <typename Msg>
  void wake_on_data(const Reader<Msg>& reader, bool wake) {
    wake_on_data_raw(reader.raw(), wake);
  }
  // Returns true if woken by data or wake(), false on timeout.
  bool wait(std::chrono::microseconds timeout);
  void wake();  // safe from a signal-handling thread

 private:
  void attach_raw(dds::DataReader* reader);
  void wake_on_data_raw(dds::DataReader* reader, bool wake);
  dds::WaitSet waitset_;
  dds::GuardCondition guard_;
};

// Call first in main(), before any DDS entity exists: blocks SIGINT/SIGTERM/SIGHUP in every
// thread and handles them on one thread of its own, which sets shutdown_requested() and
// wakes every DataWaiter and every wait for a reader. A second signal ends the process at
// once, after the last-resort hook.
void install_shutdown_handler();
// Run just before a second signal ends the process with std::_Exit (no destructors, no
// atexit): e.g. tacit-teleop's restore of a raw terminal. Must be async-signal-safe.
void set_last_resort_hook(void (*hook)() noexcept);
bool shutdown_requested();
void request_shutdown();

}  // namespace tacit::contract
