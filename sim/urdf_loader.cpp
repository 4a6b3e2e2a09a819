#include "sim/urdf_loader.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace twin {
namespace {

namespace fs = std::filesystem;

// urdfdom reports its errors only through console_bridge; we capture them so that they end up in
// the InputError instead of on stderr. console_bridge's handler is process-global, hence the lock.
class ErrorCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};
std::mutex g_urdfdom_mutex;

// urdfdom names the offending element as "joint [x]" or "link [x]"; turn that into our field name.
std::string elementFromUrdfdomMessage(const std::string& message) {
  std::smatch m;
  if (std::regex_search(message, m, std::regex(R"((joint|link|Joint|Link)\s*\[([^\]]*)\])"))) {
    std::string kind = m[1].str();
    kind[0] = static_cast<char>(std::tolower(kind[0]));
    // "parent link [a] of joint [b]": the joint is the element to fix.
    std::smatch j;
    if (std::regex_search(message, j, std::regex(R"(of joint \[([^\]]*)\])"))) return "joint '" + j[1].str() + "'";
    return kind + " '" + m[2].str() + "'";
  }
  return "";
}

// urdfdom takes any number strtod takes: "inf" and 1e308 reach us as values, and must stop here.
// The bounds are far past any robot arm's (a link 10 m long, an origin 100 m away, a link of 10 t),
// so that they catch corrupt files, never a real robot.
constexpr double kMaxLength_m = 10, kMaxOffset_m = 100, kMaxMass_kg = 1e4;

Eigen::Isometry3d toIsometry(const urdf::Pose& pose, const std::string& urdf_path, const std::string& element) {
  const double p[3] = {pose.position.x, pose.position.y, pose.position.z};
  for (double c : p)
    if (!(std::abs(c) <= kMaxOffset_m))
      throw InputError(urdf_path, element, "origin xyz has " + numberForMessage(c) + ", expected a finite offset within " +
                                               numberForMessage(kMaxOffset_m) + " m");
  const double q[4] = {pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z};
  for (double c : q)
    if (!std::isfinite(c)) throw InputError(urdf_path, element, "origin rpy is not finite, expected angles in radians");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

std::string resolveMesh(const std::string& urdf_path, const std::string& element, const std::string& filename) {
  std::string name = filename;
  if (name.rfind("package://", 0) == 0) {
    throw InputError(urdf_path, element,
                     "mesh '" + filename + "' uses package://, expected a path relative to the URDF's folder");
  }
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  fs::path p(name);
  if (p.is_relative()) p = fs::path(urdf_path).parent_path() / p;
  if (!fs::is_regular_file(p)) {
    throw InputError(urdf_path, element, "mesh file '" + p.string() + "' does not exist (expected an existing mesh file)");
  }
  return fs::absolute(p).lexically_normal().string();
}

GeometryDescription toGeometry(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& urdf_path,
                               const std::string& element) {
  GeometryDescription out;
  out.X_LG = toIsometry(origin, urdf_path, element);
  auto positive = [&](double v, const char* what) {
    if (!(v > 0 && v <= kMaxLength_m)) {
      throw InputError(urdf_path, element,
                       std::string(what) + " is " + numberForMessage(v) + ", expected a length in (0, " +
                           numberForMessage(kMaxLength_m) + "] m");
    }
    return v;
  };
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      out.type = GeometryDescription::Type::kBox;
      out.box_size_m = Eigen::Vector3d(positive(b.dim.x, "box size x"), positive(b.dim.y, "box size y"),
                                       positive(b.dim.z, "box size z"));
      break;
    }
    case urdf::Geometry::SPHERE:
      out.type = GeometryDescription::Type::kSphere;
      out.radius_m = positive(static_cast<const urdf::Sphere&>(g).radius, "sphere radius");
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      out.type = GeometryDescription::Type::kCylinder;
      out.radius_m = positive(c.radius, "cylinder radius");
      out.length_m = positive(c.length, "cylinder length");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      out.type = GeometryDescription::Type::kMesh;
      out.mesh_path = resolveMesh(urdf_path, element, m.filename);
      out.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      for (double c : {m.scale.x, m.scale.y, m.scale.z})
        if (!(std::abs(c) > 0 && std::abs(c) <= 1e3))
          throw InputError(urdf_path, element, "mesh scale has " + numberForMessage(c) + ", expected non-zero factors within 1000");
      break;
    }
  }
  return out;
}

LinkDescription toLink(const urdf::Link& l, const std::string& urdf_path) {
  LinkDescription out;
  out.name = l.name;
  const std::string element = "link '" + l.name + "'";
  if (l.inertial) {
    const auto& in = *l.inertial;
    if (!(in.mass > 0 && in.mass <= kMaxMass_kg)) {
      throw InputError(urdf_path, element,
                       "inertial mass is " + numberForMessage(in.mass) + " kg, expected a mass in (0, " +
                           numberForMessage(kMaxMass_kg) + "] kg (omit <inertial> for a massless frame)");
    }
    for (double c : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz})
      if (!std::isfinite(c))
        throw InputError(urdf_path, element, "inertia has " + numberForMessage(c) + ", expected finite kg m^2");
    out.mass_kg = in.mass;
    out.X_LI = toIsometry(in.origin, urdf_path, element + " inertial");
    out.I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(out.I_I).eigenvalues();
    // Principal moments of a real body are positive and obey I1 + I2 >= I3 (sorted ascending).
    const double slack = 1e-9 * eig.cwiseAbs().maxCoeff();
    if (!(eig(0) > 0) || eig(0) + eig(1) < eig(2) - slack) {
      std::ostringstream msg;
      msg << "inertia has principal moments (" << eig(0) << ", " << eig(1) << ", " << eig(2)
          << ") kg m^2, expected a positive-definite tensor whose moments obey the triangle inequality";
      throw InputError(urdf_path, element, msg.str());
    }
  }
  for (const auto& c : l.collision_array) {
    if (c && c->geometry) out.collisions.push_back(toGeometry(*c->geometry, c->origin, urdf_path, element + " collision"));
  }
  for (const auto& v : l.visual_array) {
    if (v && v->geometry) out.visuals.push_back(toGeometry(*v->geometry, v->origin, urdf_path, element + " visual"));
  }
  return out;
}

JointDescription toJoint(const urdf::Joint& j, const std::string& urdf_path) {
  JointDescription out;
  out.name = j.name;
  const std::string element = "joint '" + j.name + "'";
  out.parent_link = j.parent_link_name;
  out.child_link = j.child_link_name;
  out.X_PJ = toIsometry(j.parent_to_joint_origin_transform, urdf_path, element);
  switch (j.type) {
    case urdf::Joint::REVOLUTE: out.type = JointDescription::Type::kRevolute; break;
    case urdf::Joint::CONTINUOUS: out.type = JointDescription::Type::kContinuous; break;
    case urdf::Joint::PRISMATIC: out.type = JointDescription::Type::kPrismatic; break;
    case urdf::Joint::FIXED: out.type = JointDescription::Type::kFixed; break;
    default:
      throw InputError(urdf_path, element, "unsupported joint type, expected revolute, continuous, prismatic or fixed");
  }
  if (!out.moves()) return out;
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!(axis.norm() > 1e-9) || !axis.allFinite())
    throw InputError(urdf_path, element, "axis is zero or not finite, expected a direction");
  out.axis_J = axis.normalized();
  if (j.dynamics) {
    out.damping = j.dynamics->damping;
    out.friction = j.dynamics->friction;
    if (!(out.damping >= 0 && out.friction >= 0) || !std::isfinite(out.damping) || !std::isfinite(out.friction)) {
      throw InputError(urdf_path, element, "dynamics damping/friction must be finite and >= 0");
    }
  }
  if (out.type == JointDescription::Type::kContinuous) {
    out.lower = -std::numeric_limits<double>::infinity();
    out.upper = std::numeric_limits<double>::infinity();
  }
  if (j.limits) {
    if (out.type != JointDescription::Type::kContinuous) {
      out.lower = j.limits->lower;
      out.upper = j.limits->upper;
    }
    out.effort = j.limits->effort;
    out.velocity = j.limits->velocity;
  }
  if (out.lower > out.upper) {
    throw InputError(urdf_path, element,
                     "limit lower " + std::to_string(out.lower) + " > upper " + std::to_string(out.upper) +
                         ", expected lower <= upper");
  }
  if (!(out.effort > 0) || !(out.velocity > 0) || !std::isfinite(out.effort) || !std::isfinite(out.velocity)) {
    throw InputError(urdf_path, element, "limit effort and velocity must be finite and > 0 for a moving joint");
  }
  if (out.type != JointDescription::Type::kContinuous && !(std::isfinite(out.lower) && std::isfinite(out.upper)))
    throw InputError(urdf_path, element, "limit lower and upper must be finite (a joint without limits is continuous)");
  return out;
}

}  // namespace

RobotDescription loadUrdf(const std::string& urdf_path) {
  const std::string text = readTextFile(urdf_path, "the URDF file");

  urdf::ModelInterfaceSharedPtr model;
  ErrorCapture capture;
  {
    std::lock_guard<std::mutex> lock(g_urdfdom_mutex);
    console_bridge::useOutputHandler(&capture);
    model = urdf::parseURDF(text);
    console_bridge::restorePreviousOutputHandler();
  }
  // urdfdom 3.0 logs an element it cannot parse (e.g. a cylinder radius "abc") and then leaves it
  // out and returns the rest of the model: a link would silently lose its collision shape. Any
  // error it logged makes the file invalid.
  if (!model || !capture.errors.empty()) {
    std::string detail = capture.errors.empty() ? std::string("unknown error") : capture.errors.front();
    for (std::size_t i = 1; i < capture.errors.size(); ++i) detail += "; " + capture.errors[i];
    std::string element;
    for (const auto& e : capture.errors) {
      if (element.empty()) element = elementFromUrdfdomMessage(e);
    }
    throw InputError(urdf_path, element,
                     model ? "an element could not be parsed (expected valid numbers and attributes): " + detail
                           : "invalid URDF (expected well-formed XML with a single link tree): " + detail);
  }

  RobotDescription robot;
  robot.name = model->getName();
  robot.source_path = urdf_path;
  robot.root_link = model->getRoot()->name;
  // Breadth-first from the root, children in name order, so the order is deterministic and every
  // parent comes before its children (what a Featherstone multibody needs).
  std::vector<urdf::LinkConstSharedPtr> queue{model->getRoot()};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const urdf::Link& l = *queue[head];
    robot.links.push_back(toLink(l, urdf_path));
    if (l.parent_joint) robot.joints.push_back(toJoint(*l.parent_joint, urdf_path));
    std::map<std::string, urdf::LinkConstSharedPtr> children;
    for (const auto& c : l.child_links) children.emplace(c->name, c);
    for (const auto& kv : children) queue.push_back(kv.second);
  }
  return robot;
}

std::string defaultRobotUrdfPath() { return std::string(TWIN_ASSETS_DIR) + "/robots/ur5e_gripper.urdf"; }

}  // namespace twin
