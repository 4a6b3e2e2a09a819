#include "core/robot_description.h"

#include <algorithm>
#include <map>

#include "core/error.h"

namespace twin {

const LinkDescription& RobotDescription::link(const std::string& name) const {
  for (const auto& l : links) {
    if (l.name == name) return l;
  }
  TWIN_DEMAND(false, "robot '" + this->name + "' has no link '" + name + "'");
  throw InvariantError("unreachable");
}

const JointDescription& RobotDescription::joint(const std::string& name) const {
  for (const auto& j : joints) {
    if (j.name == name) return j;
  }
  TWIN_DEMAND(false, "robot '" + this->name + "' has no joint '" + name + "'");
  throw InvariantError("unreachable");
}

bool RobotDescription::hasLink(const std::string& name) const {
  return std::any_of(links.begin(), links.end(), [&](const LinkDescription& l) { return l.name == name; });
}

const JointDescription* RobotDescription::parentJoint(const std::string& link_name) const {
  for (const auto& j : joints) {
    if (j.child_link == link_name) return &j;
  }
  return nullptr;
}

std::vector<const JointDescription*> RobotDescription::chainTo(const std::string& link_name) const {
  link(link_name);  // validates the name
  std::vector<const JointDescription*> chain;
  for (const JointDescription* j = parentJoint(link_name); j != nullptr; j = parentJoint(j->parent_link)) {
    chain.push_back(j);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

double RobotDescription::totalMass() const {
  double m = 0;
  for (const auto& l : links) m += l.mass_kg;
  return m;
}

SubtreeMass subtreeMass(const RobotDescription& robot, const std::string& link) {
  robot.link(link);  // throws with the name when there is no such link
  // Links are in tree order, so a parent's pose (relative to `link`) is known before its children's.
  std::map<std::string, Eigen::Isometry3d> X_SL{{link, Eigen::Isometry3d::Identity()}};
  for (const JointDescription& j : robot.joints) {
    const auto parent = X_SL.find(j.parent_link);
    if (parent != X_SL.end()) X_SL[j.child_link] = parent->second * j.X_PJ;
  }
  SubtreeMass out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& [name, X] : X_SL) {
    const LinkDescription& l = robot.link(name);
    out.mass_kg += l.mass_kg;
    moment += l.mass_kg * (X * l.com_L());
  }
  if (out.mass_kg > 0) out.com_m = moment / out.mass_kg;
  return out;
}

}  // namespace twin
