// RAII over Fast DDS: a participant configured from DdsParams (loopback
// UDPv4 + shared memory, domain id, optional DDS Security) with typed
// writers and readers. Reader callbacks run on Fast DDS threads; they only
// copy samples into a mutex-guarded inbox and never throw.
#ifndef T2M_HW_DDS_PARTICIPANT_H_
#define T2M_HW_DDS_PARTICIPANT_H_

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <string>

#include "hw/bridge_config.h"
#include "hw/qos.h"

namespace t2m::hw {

namespace dds = eprosima::fastdds::dds;

// A DDS writer's GUID: which process and writer a sample came from.
using WriterId = eprosima::fastrtps::rtps::GUID_t;
// "01.0f.…|0.0.1.3": for log lines and the hand's status.
std::string WriterIdText(const WriterId& id);

class DdsParticipant {
 public:
  // Throws std::runtime_error (e.g. bad security files) with the reason.
  DdsParticipant(const DdsParams& params, const std::string& name);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  // The topic "<prefix>/<name>" of type PubSub (registered once).
  template <typename PubSub>
  dds::Topic* GetTopic(const std::string& name) {
    const std::string full = params_.topic_prefix + "/" + name;
    auto it = topics_.find(full);
    if (it != topics_.end()) return it->second;
    dds::TypeSupport type(new PubSub());
    type.register_type(participant_);
    return topics_[full] = MakeTopic(full, type.get_type_name());
  }

  dds::Publisher* publisher() { return publisher_; }
  dds::Subscriber* subscriber() { return subscriber_; }
  const DdsParams& params() const { return params_; }

 private:
  dds::Topic* MakeTopic(const std::string& name, const std::string& type);

  DdsParams params_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, dds::Topic*> topics_;
};

// A typed data writer, deleted with this object.
template <typename T, typename PubSub>
class Writer {
 public:
  Writer(DdsParticipant& p, const std::string& topic, TopicKind kind,
         double rate)
      : participant_(p) {
    writer_ = p.publisher()->create_datawriter(p.GetTopic<PubSub>(topic),
                                               WriterQos(kind, rate));
    if (!writer_)
      throw std::runtime_error("DDS: cannot create a writer on " + topic);
  }
  ~Writer() { participant_.publisher()->delete_datawriter(writer_); }
  bool Write(T& sample) { return writer_->write(&sample); }
  // This writer's GUID, as readers see it in a sample's identity.
  WriterId id() const { return writer_->guid(); }
  // Deadline misses this writer offered (it published too slowly).
  int DeadlineMisses() const {
    dds::OfferedDeadlineMissedStatus status;
    writer_->get_offered_deadline_missed_status(status);
    return status.total_count;
  }
  int Matched() const {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  DdsParticipant& participant_;
  dds::DataWriter* writer_ = nullptr;
};

// A typed reader that queues what arrives (at most `capacity`, oldest
// dropped and counted), for a control loop to drain.
template <typename T, typename PubSub>
class Reader : public dds::DataReaderListener {
 public:
  Reader(DdsParticipant& p, const std::string& topic, TopicKind kind,
         double rate, size_t capacity = 64)
      : participant_(p), capacity_(capacity) {
    reader_ = p.subscriber()->create_datareader(p.GetTopic<PubSub>(topic),
                                                ReaderQos(kind, rate), this);
    if (!reader_)
      throw std::runtime_error("DDS: cannot create a reader on " + topic);
  }
  ~Reader() override { participant_.subscriber()->delete_datareader(reader_); }

  void on_data_available(dds::DataReader* reader) override {
    try {
      T sample;
      dds::SampleInfo info;
      while (reader->take_next_sample(&sample, &info) ==
             eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        std::lock_guard<std::mutex> lock(mutex_);
        if (queue_.size() >= capacity_) {
          queue_.pop_front();
          sources_.pop_front();
          ++dropped_;
        }
        queue_.push_back(sample);
        sources_.push_back(info.sample_identity.writer_guid());
        ++received_;
        arrived_.notify_all();
      }
    } catch (...) {
      ++callback_errors_;  // never unwind into Fast DDS
    }
  }
  void on_requested_deadline_missed(
      dds::DataReader*, const dds::RequestedDeadlineMissedStatus&) override {
    ++deadline_misses_;
  }

  // Blocks until something is queued or `seconds` pass; true if queued.
  bool WaitForData(double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    return arrived_.wait_for(lock, std::chrono::duration<double>(seconds),
                             [this] { return !queue_.empty(); });
  }
  // Everything queued, oldest first.
  std::deque<T> Drain() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::deque<T> out;
    out.swap(queue_);
    sources_.clear();
    return out;
  }
  // The same with each sample's writer (a hand tells its controllers apart).
  std::deque<T> Drain(std::deque<WriterId>* sources) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::deque<T> out;
    out.swap(queue_);
    sources->clear();
    sources->swap(sources_);
    return out;
  }
  // The newest sample (and drops the rest); false if none arrived.
  bool TakeLatest(T* out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return false;
    *out = queue_.back();
    queue_.clear();
    sources_.clear();
    return true;
  }
  uint64_t received() const { return received_; }
  uint64_t dropped() const { return dropped_; }
  uint64_t deadline_misses() const { return deadline_misses_; }
  uint64_t callback_errors() const { return callback_errors_; }

 private:
  DdsParticipant& participant_;
  dds::DataReader* reader_ = nullptr;
  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<T> queue_;
  std::deque<WriterId> sources_;  // the writer of each queued sample
  std::atomic<uint64_t> received_{0}, dropped_{0}, deadline_misses_{0},
      callback_errors_{0};
};

}  // namespace t2m::hw

#endif  // T2M_HW_DDS_PARTICIPANT_H_
