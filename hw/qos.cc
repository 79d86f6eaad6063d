#include "hw/qos.h"

namespace t2m::hw {
namespace {

using eprosima::fastdds::dds::AUTOMATIC_LIVELINESS_QOS;
using eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
using eprosima::fastdds::dds::DATAREADER_QOS_DEFAULT;
using eprosima::fastdds::dds::DataReaderQos;
using eprosima::fastdds::dds::DATAWRITER_QOS_DEFAULT;
using eprosima::fastdds::dds::DataWriterQos;
using eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS;
using eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
using eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
using eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
using eprosima::fastrtps::Duration_t;

double DeadlineSeconds(TopicKind kind, double rate) {
  return kind == TopicKind::kStream ? 3.0 / rate : 2.5 / rate;
}

template <typename Qos>
void Common(Qos& qos, TopicKind kind, double rate) {
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.reliability().kind = kind == TopicKind::kStream
                               ? BEST_EFFORT_RELIABILITY_QOS
                               : RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = kind == TopicKind::kLatched
                              ? TRANSIENT_LOCAL_DURABILITY_QOS
                              : VOLATILE_DURABILITY_QOS;
  if (kind != TopicKind::kLatched)
    qos.deadline().period = Duration_t(DeadlineSeconds(kind, rate));
  if (kind == TopicKind::kCommand) {
    qos.liveliness().kind = AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = Duration_t(kCommandLease);
  }
  qos.data_sharing().off();
}

}  // namespace

DataWriterQos WriterQos(TopicKind kind, double rate) {
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  Common(qos, kind, rate);
  if (kind == TopicKind::kCommand)
    qos.liveliness().announcement_period = Duration_t(kCommandLease / 3);
  // Reliable writers resend quickly on loopback.
  qos.reliable_writer_qos().times.heartbeatPeriod = Duration_t(0.05);
  return qos;
}

DataReaderQos ReaderQos(TopicKind kind, double rate) {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  Common(qos, kind, rate);
  return qos;
}

}  // namespace t2m::hw
