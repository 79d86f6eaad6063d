// The ROS master's address, checked before roscpp sees it: roscpp aborts
// the process (FATAL, then SIGTRAP) on a URI it cannot parse or an unset
// ROS_MASTER_URI, and its XML-RPC connect to an unroutable host blocks for
// minutes, past any timeout of ours. No roscpp here, so it is testable
// everywhere.
#ifndef T2M_HW_ROS_MASTER_URI_H_
#define T2M_HW_ROS_MASTER_URI_H_

#include <string>

namespace t2m::hw {

struct MasterAddress {
  std::string uri;   // as given
  std::string host;  // name or IPv4/IPv6 literal
  int port = 0;      // 1-65535
};

// `configured` (ros.master_uri or --master), else $ROS_MASTER_URI. Throws
// std::invalid_argument in one line unless it reads http://host:port[/].
MasterAddress ResolveMasterUri(const std::string& configured);

// True if a TCP connection to the master opens within `timeout_s`
// (a non-blocking connect polled against the deadline).
bool MasterReachable(const MasterAddress& master, double timeout_s);

// What a master probe found: nothing listening, a listener that never
// answers an XML-RPC call (roscpp's own call would block on it forever), or
// a master.
enum class MasterProbe { kUnreachable, kSilent, kAnswers };

// Connects within `timeout_s`, sends the master API's getPid and waits for
// an HTTP reply against the same deadline (a non-blocking socket polled;
// nothing here can block past it).
MasterProbe ProbeMaster(const MasterAddress& master, double timeout_s);

}  // namespace t2m::hw

#endif  // T2M_HW_ROS_MASTER_URI_H_
