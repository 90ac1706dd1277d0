#pragma once
// Thin Fast DDS helpers for the process shells: a participant made from the XML profiles,
// typed writers and readers made from the topic table, and a wait that wakes on data.
// Everything QoS comes from deploy/dds/tacit_profiles.xml.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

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
};

template <typename Msg>
class Writer {
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

 public:
  Writer() = default;
  Writer(dds::DataWriter* writer) : writer_(writer) {}
  bool write(const Msg& sample) { return writer_ && writer_->write(const_cast<Msg*>(&sample)); }
  dds::DataWriter* raw() const { return writer_; }
  explicit operator bool() const { return writer_ != nullptr; }
  // Readers this writer has discovered and matched.
  int matched() const {
    dds::PublicationMatchedStatus st;
    return writer_ && writer_->get_publication_matched_status(st) == ReturnCode::RETCODE_OK
               ? st.current_count
               : 0;
  }

 private:
  dds::DataWriter* writer_ = nullptr;
};

template <typename Msg>
class Reader {
 public:
  Reader() = default;
  Reader(dds::DataReader* reader) : reader_(reader) {}

  // Takes every available sample; calls on_sample(const Msg&) for each valid one and
  // counts the invalid (non-finite, out-of-range, malformed) ones. Returns samples taken.
  template <typename F>
  int take(F&& on_sample) {
    int n = 0;
    dds::SampleInfo info;
    while (reader_ && reader_->take_next_sample(&scratch_, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++n;
      if (!is_valid(scratch_)) {
        rejected_.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      on_sample(static_cast<const Msg&>(scratch_));
    }
    return n;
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
  dds::DataReader* reader_ = nullptr;
  Msg scratch_{};
  std::atomic<std::uint64_t> rejected_{0};
};

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  template <typename Msg, typename PubSub>
  Writer<Msg> writer(const Topic<Msg, PubSub>& topic, std::string_view robot = {}) {
    return Writer<Msg>(make_writer(topic_for(topic, robot), topic.writer_profile));
  }
  template <typename Msg, typename PubSub>
  std::unique_ptr<Reader<Msg>> reader(const Topic<Msg, PubSub>& topic,
                                      std::string_view robot = {}) {
    return std::make_unique<Reader<Msg>>(
        make_reader(topic_for(topic, robot), topic.reader_profile));
  }

  // Deletes a reader this participant made (nothing is delivered to it any more).
  template <typename Msg>
  void close(std::unique_ptr<Reader<Msg>>& reader) {
    if (reader && reader->raw()) subscriber_->delete_datareader(reader->raw());
    reader.reset();
  }

  int domain_id() const { return domain_id_; }
  const std::string& profile() const { return profile_; }
  dds::DomainParticipant* raw() const { return participant_; }

 private:
  template <typename Msg, typename PubSub>
  dds::Topic* topic_for(const Topic<Msg, PubSub>& topic, std::string_view robot) {
    if (topic.per_robot() && !valid_robot_id(robot)) {
      throw DdsError("invalid robot id '" + std::string(robot) + "' for topic " +
                     std::string(topic.pattern));
    }
    return find_or_create_topic(topic_name(topic, robot), dds::TypeSupport(new PubSub()));
  }
  dds::Topic* find_or_create_topic(const std::string& name, dds::TypeSupport type);
  dds::DataWriter* make_writer(dds::Topic* topic, std::string_view profile);
  dds::DataReader* make_reader(dds::Topic* topic, std::string_view profile);

  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, dds::Topic*> topics_;
  int domain_id_ = 0;
  std::string profile_;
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
  // Returns true if woken by data or wake(), false on timeout.
  bool wait(std::chrono::microseconds timeout);
  void wake();  // safe from a signal-handling thread

 private:
  void attach_raw(dds::DataReader* reader);
  dds::WaitSet waitset_;
  dds::GuardCondition guard_;
};

// Call first in main(), before any DDS entity exists: blocks SIGINT/SIGTERM in every
// thread and handles them on one thread of its own, which sets shutdown_requested() and
// wakes every DataWaiter.
void install_shutdown_handler();
bool shutdown_requested();
void request_shutdown();

}  // namespace tacit::contract
