#include "calibration/twin/graded_sphere_mesh.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "sim/tet_mesh_generators.h"

namespace twin::calibration {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

/// Keeps the tets whose centroid lies above z = 0 and renumbers their nodes in order of first use.
TetMesh upperHalf(const TetMesh& full) {
  TetMesh out;
  std::vector<int> index(full.nodes.size(), -1);
  for (const auto& t : full.tets) {
    double zc = 0;
    for (int k : t) zc += full.nodes[static_cast<std::size_t>(k)].z();
    if (zc <= 0) continue;
    std::array<int, 4> u{};
    for (int k = 0; k < 4; ++k) {
      int& id = index[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
      if (id < 0) {
        id = static_cast<int>(out.nodes.size());
        out.nodes.push_back(full.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])]);
      }
      u[static_cast<std::size_t>(k)] = id;
    }
    out.tets.push_back(u);
  }
  return out;
}

}  // namespace

TetMesh makePoleGradedSphere(const GradedSphereSpec& spec) {
  if (!(spec.radius_m > 0) || !std::isfinite(spec.radius_m))
    throw InputError("graded sphere", "radius_m", "expected a positive finite radius in metres");
  if (spec.cells < 4 || spec.cells % 2 != 0)
    throw InputError("graded sphere", "cells", "expected an even cell count >= 4 (a node at each pole and a node "
                                               "plane on the equator), found " + std::to_string(spec.cells));
  if (!(spec.polar_grading > 0 && spec.polar_grading <= 1))
    throw InputError("graded sphere", "polar_grading", "expected a value in (0, 1]");
  if (!(spec.depth_grading >= 0 && spec.depth_grading < 1))
    throw InputError("graded sphere", "depth_grading", "expected a value in [0, 1)");
  const double R = spec.radius_m;
  // cellsAlong(2R, 2R / cells) == cells: the underlying uniform ball.
  TetMesh mesh = makeSphere(R, 2.0 * R / spec.cells);
  if (spec.hemisphere) mesh = upperHalf(mesh);
  const double beta = spec.polar_grading, alpha0 = spec.depth_grading;
  for (auto& p : mesh.nodes) {
    const double r = p.norm();
    if (r < 1e-12 * R) continue;
    const double theta = std::acos(std::clamp(p.z() / r, -1.0, 1.0));
    const bool upper = theta <= kHalfPi;
    const double t = upper ? theta : M_PI - theta;  // from the nearer pole
    const double s = t / kHalfPi;
    const double g = t * (beta + (1.0 - beta) * s);
    const double alpha = alpha0 * (1.0 - s) * (1.0 - s);
    const double x = std::min(1.0, r / R);
    const double r_new = R * x * (1.0 + alpha * (1.0 - x));
    const double theta_new = upper ? g : M_PI - g;
    const double phi = std::atan2(p.y(), p.x());
    const double rho = r_new * std::sin(theta_new);
    p = Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), r_new * std::cos(theta_new));
  }
  mesh.surface = extractSurface(mesh.tets);
  validate(mesh);
  return mesh;
}

}  // namespace twin::calibration
