#include "sim/scene/xml_element.h"

#include <cstdio>

#include "common/xml_escape.h"

namespace t2m::sim {
std::string FormatNumber(double value) {
  if (value == 0.0) return "0";  // also folds -0
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

XmlElement& XmlElement::Set(const std::string& key, const std::string& value) {
  for (auto& [k, v] : attributes_) {
    if (k == key) {
      v = value;
      return *this;
    }
  }
  attributes_.emplace_back(key, value);
  return *this;
}

XmlElement& XmlElement::Set(const std::string& key, const char* value) {
  return Set(key, std::string(value));
}

XmlElement& XmlElement::Set(const std::string& key, double value) {
  return Set(key, FormatNumber(value));
}

XmlElement& XmlElement::Set(const std::string& key, int value) {
  return Set(key, std::to_string(value));
}

XmlElement& XmlElement::Set(const std::string& key,
                            std::initializer_list<double> values) {
  return Set(key, std::vector<double>(values));
}

XmlElement& XmlElement::Set(const std::string& key,
                            const std::vector<double>& values) {
  std::string joined;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) joined += ' ';
    joined += FormatNumber(values[i]);
  }
  return Set(key, joined);
}

XmlElement& XmlElement::Add(const std::string& tag) {
  children_.push_back(std::make_unique<XmlElement>(tag));
  return *children_.back();
}

std::string XmlElement::ToString() const {
  std::string out;
  Write(out, 0);
  return out;
}

void XmlElement::Write(std::string& out, int depth) const {
  out.append(2 * depth, ' ');
  out += '<' + tag_;
  for (const auto& [k, v] : attributes_)
    out += ' ' + k + "=\"" + common::XmlEscape(v) + '"';
  if (children_.empty()) {
    out += "/>\n";
    return;
  }
  out += ">\n";
  for (const auto& child : children_) child->Write(out, depth + 1);
  out.append(2 * depth, ' ');
  out += "</" + tag_ + ">\n";
}

}  // namespace t2m::sim
