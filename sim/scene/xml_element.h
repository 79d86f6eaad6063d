// A minimal XML element tree for generating MJCF from code. Numbers are
// formatted with enough digits to round-trip, strings are escaped.
#ifndef T2M_SIM_SCENE_XML_ELEMENT_H_
#define T2M_SIM_SCENE_XML_ELEMENT_H_

#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace t2m::sim {

class XmlElement {
 public:
  explicit XmlElement(std::string tag) : tag_(std::move(tag)) {}

  // Attribute setters return *this so that elements can be built inline.
  XmlElement& Set(const std::string& key, const std::string& value);
  XmlElement& Set(const std::string& key, const char* value);
  XmlElement& Set(const std::string& key, double value);
  XmlElement& Set(const std::string& key, int value);
  XmlElement& Set(const std::string& key, std::initializer_list<double> values);
  XmlElement& Set(const std::string& key, const std::vector<double>& values);

  // Appends a child and returns a reference to it (stable: children are
  // heap-allocated).
  XmlElement& Add(const std::string& tag);

  const std::string& tag() const { return tag_; }

  std::string ToString() const;

 private:
  void Write(std::string& out, int depth) const;

  std::string tag_;
  std::vector<std::pair<std::string, std::string>> attributes_;
  std::vector<std::unique_ptr<XmlElement>> children_;
};

// Formats a number compactly ("0.5", "1e-05") but exactly enough for MJCF.
std::string FormatNumber(double value);

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_XML_ELEMENT_H_
