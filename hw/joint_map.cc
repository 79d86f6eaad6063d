#include "hw/joint_map.h"

#include <stdexcept>

namespace t2m::hw {
namespace {
// Fingers whose J1 and J2 share a motor on the real hand.
constexpr const char* kCoupled[] = {"FF", "MF", "RF", "LF"};
}  // namespace

HandKind ParseHandKind(const std::string& name) {
  if (name == "sim") return HandKind::kSimulated;
  if (name == "real") return HandKind::kReal;
  throw std::invalid_argument("hand '" + name + "': expected sim or real");
}

const std::vector<std::string>& StateJointNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& joint : sim::kHandJoints) n.push_back(joint.name);
    n.push_back("rh_WRJ1");
    n.push_back("rh_WRJ2");
    return n;
  }();
  return names;
}

int FingerJointIndex(const std::string& name) {
  for (int i = 0; i < sim::kNumHandJoints; ++i)
    if (name == sim::kHandJoints[i].name) return i;
  return -1;
}

bool CoupledJointIndices(const std::string& name, int* j2, int* j1) {
  for (const char* code : kCoupled) {
    const std::string prefix = std::string("rh_") + code;
    if (name == prefix + "J0") {
      *j2 = FingerJointIndex(prefix + "J2");
      *j1 = FingerJointIndex(prefix + "J1");
      return true;
    }
  }
  return false;
}

std::vector<std::string> CommandJointNames(HandKind kind) {
  std::vector<std::string> names;
  for (const auto& joint : sim::kHandJoints) {
    const std::string n = joint.name;
    const bool coupled = kind == HandKind::kReal && n != "rh_THJ1" &&
                         n != "rh_THJ2" && (n.back() == '1' || n.back() == '2');
    if (!coupled) {
      names.push_back(n);
    } else if (n.back() == '2') {
      names.push_back(n.substr(0, n.size() - 1) + "0");  // J2 slot → J0
    }
  }
  return names;
}

std::vector<double> TargetsToCommand(HandKind kind,
                                     const sim::JointValues& targets) {
  std::vector<double> values;
  for (const std::string& name : CommandJointNames(kind)) {
    int j2 = -1, j1 = -1;
    if (CoupledJointIndices(name, &j2, &j1))
      values.push_back(targets[j2] + targets[j1]);
    else
      values.push_back(targets[FingerJointIndex(name)]);
  }
  return values;
}

bool NamedToPolicyOrder(const std::vector<std::string>& names,
                        const std::vector<double>& values, bool allow_extra,
                        sim::JointValues* out, std::string* error) {
  if (names.size() != values.size()) {
    *error = std::to_string(names.size()) + " names but " +
             std::to_string(values.size()) + " values";
    return false;
  }
  std::array<int, sim::kNumHandJoints> seen{};
  for (size_t i = 0; i < names.size(); ++i) {
    const int index = FingerJointIndex(names[i]);
    int j2 = -1, j1 = -1;
    if (index >= 0) {
      (*out)[index] = values[i];
      ++seen[index];
    } else if (CoupledJointIndices(names[i], &j2, &j1)) {
      (*out)[j2] = (*out)[j1] = values[i] / 2;
      ++seen[j2];
      ++seen[j1];
    } else if (!allow_extra) {
      *error = "unknown joint '" + names[i] + "'";
      return false;
    }
  }
  for (int j = 0; j < sim::kNumHandJoints; ++j) {
    if (seen[j] != 1) {
      *error = std::string(seen[j] ? "duplicate" : "missing") + " joint " +
               sim::kHandJoints[j].name;
      return false;
    }
  }
  return true;
}

}  // namespace t2m::hw
