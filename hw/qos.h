// The QoS of every topic, chosen here and nowhere else:
//   state, tactile, lid  best effort, keep last 1, deadline 3 hand periods:
//                        a late sample is worthless, the next one replaces it
//   command              reliable, keep last 1, deadline 2.5 deploy periods,
//                        automatic liveliness with a 250 ms lease (the hand's
//                        watchdog): every target arrives unless superseded
//   e-stop               reliable, transient local, keep last 1: a hand that
//                        starts (or reconnects) late still sees it
//   status               reliable, transient local, keep last 1
// Data sharing is off: samples go through the shared-memory transport, whose
// segments Fast DDS reclaims after a crash.
#ifndef T2M_HW_QOS_H_
#define T2M_HW_QOS_H_

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace t2m::hw {

enum class TopicKind { kStream, kCommand, kLatched };

// `rate` is the publisher's nominal rate (Hz), for deadlines.
eprosima::fastdds::dds::DataWriterQos WriterQos(TopicKind kind, double rate);
eprosima::fastdds::dds::DataReaderQos ReaderQos(TopicKind kind, double rate);

inline constexpr double kCommandLease = 0.25;  // s, liveliness of commanders

}  // namespace t2m::hw

#endif  // T2M_HW_QOS_H_
