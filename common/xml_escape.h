// Text escaped for XML and HTML attribute values and content: the MJCF the
// scene builder writes and the run report's page share one escape.
#ifndef T2M_COMMON_XML_ESCAPE_H_
#define T2M_COMMON_XML_ESCAPE_H_

#include <string>

namespace t2m::common {

// & < > " become entities; everything else is kept.
std::string XmlEscape(const std::string& text);

}  // namespace t2m::common

#endif  // T2M_COMMON_XML_ESCAPE_H_
