// sr_robot_msgs/ShadowPST, the message Shadow's driver publishes for the
// fingertip PST pressure sensors (on /rh/tactile), declared here so the
// adapter needs no sr_robot_msgs package (not in Debian). The same wire
// format, type name and MD5 as the generated message: the MD5 is
// md5("<std_msgs/Header md5> header\nint16[] pressure\nint16[] temperature").
// One value per fingertip in Shadow's order FF, MF, RF, LF, TH; raw sensor
// units (uncalibrated).
#ifndef T2M_HW_ROS_SHADOW_PST_MSG_H_
#define T2M_HW_ROS_SHADOW_PST_MSG_H_

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <std_msgs/Header.h>

#include <boost/shared_ptr.hpp>
#include <cstdint>
#include <vector>

namespace t2m::hw::ros_bridge {

struct ShadowPst {
  std_msgs::Header header;
  std::vector<int16_t> pressure;
  std::vector<int16_t> temperature;

  using Ptr = boost::shared_ptr<ShadowPst>;
  using ConstPtr = boost::shared_ptr<const ShadowPst>;
};

}  // namespace t2m::hw::ros_bridge

namespace ros {
namespace message_traits {

template <>
struct IsMessage<t2m::hw::ros_bridge::ShadowPst> : TrueType {};
template <>
struct IsMessage<const t2m::hw::ros_bridge::ShadowPst> : TrueType {};
template <>
struct HasHeader<t2m::hw::ros_bridge::ShadowPst> : TrueType {};

template <>
struct MD5Sum<t2m::hw::ros_bridge::ShadowPst> {
  static const char* value() { return "ab86b3368a7316c12291b90583e1910e"; }
  static const char* value(const t2m::hw::ros_bridge::ShadowPst&) {
    return value();
  }
  static const uint64_t static_value1 = 0xab86b3368a7316c1ULL;
  static const uint64_t static_value2 = 0x2291b90583e1910eULL;
};

template <>
struct DataType<t2m::hw::ros_bridge::ShadowPst> {
  static const char* value() { return "sr_robot_msgs/ShadowPST"; }
  static const char* value(const t2m::hw::ros_bridge::ShadowPst&) {
    return value();
  }
};

template <>
struct Definition<t2m::hw::ros_bridge::ShadowPst> {
  static const char* value() {
    return "Header header\n"
           "int16[] pressure\n"
           "int16[] temperature\n"
           "\n"
           "================================================================"
           "================\n"
           "MSG: std_msgs/Header\n"
           "uint32 seq\n"
           "time stamp\n"
           "string frame_id\n";
  }
  static const char* value(const t2m::hw::ros_bridge::ShadowPst&) {
    return value();
  }
};

}  // namespace message_traits

namespace serialization {

template <>
struct Serializer<t2m::hw::ros_bridge::ShadowPst> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& stream, T m) {
    stream.next(m.header);
    stream.next(m.pressure);
    stream.next(m.temperature);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};

}  // namespace serialization
}  // namespace ros

#endif  // T2M_HW_ROS_SHADOW_PST_MSG_H_
