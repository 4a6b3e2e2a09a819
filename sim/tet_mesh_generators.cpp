#include "sim/tet_mesh_generators.h"

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace twin {

namespace {

constexpr double kPi = 3.14159265358979323846;

void requirePositive(double value, const char* field) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError("", field, "must be a positive finite length in metres, got " + std::to_string(value));
}

// Node coordinates of `cells` equal intervals from a to b.
std::vector<double> uniform(double a, double b, int cells) {
  std::vector<double> v(static_cast<std::size_t>(cells) + 1);
  for (int i = 0; i <= cells; ++i) v[static_cast<std::size_t>(i)] = a + (b - a) * i / cells;
  return v;
}

// Concatenate node coordinate lists that share their end points.
std::vector<double> join(std::initializer_list<std::vector<double>> parts) {
  std::vector<double> v;
  for (const auto& p : parts) v.insert(v.end(), p.begin() + (v.empty() ? 0 : 1), p.end());
  return v;
}

// A wall band of `wallCells` cells at both ends of [-half, half], `innerCells` in between.
std::vector<double> walled(double half, double wall, int wallCells, int innerCells) {
  return join({uniform(-half, -half + wall, wallCells), uniform(-half + wall, half - wall, innerCells),
               uniform(half - wall, half, wallCells)});
}

// Map the cube [-1,1]^3 (or square, with u.z() = 0) onto the unit ball. On the shell
// rho = max|u_i| = const the point moves from the cube shell (w = 0) to the sphere of radius rho
// (w = 1); w = 1 from rho >= rhoCircular out, so that shells there are exact spheres (walls of
// hollow bodies), and w = sqrt(rho / rhoCircular) inside, which keeps the centre a plain cube grid.
// The equal-angle warp (tan) makes cells on the sphere of similar size instead of the radial
// projection's 1 : 1.7 from face centre to cube corner. Both choices were measured (exponents
// 0.5-3, warp on/off): w = rho^0.5 with the warp gave the best minimum quality over ball, ellipsoid
// and cylinder; exponents >= 2 fold the outer cells (inverted tets) on fine grids.
Eigen::Vector3d ballMap(const Eigen::Vector3d& u, double rhoCircular) {
  const double rho = u.cwiseAbs().maxCoeff();
  if (rho <= 0.0) return Eigen::Vector3d::Zero();
  const double w = rho >= rhoCircular ? 1.0 : std::sqrt(rho / rhoCircular);
  Eigen::Vector3d p = u;
  for (int i = 0; i < 3; ++i) p[i] = (1.0 - w) * u[i] + w * rho * std::tan(0.25 * kPi * u[i] / rho);
  return p * ((1.0 - w) + w * rho / p.norm());
}

// Structured grid of hexahedral cells with node coordinates x, y, z (increasing, "logical"
// coordinates, centred on 0); the cells where `inside` holds are split into 6 tets each and
// their nodes mapped to space by `map`. The split of cell (i,j,k) is the Kuhn/Freudenthal one
// (six tets around the main diagonal), mirrored per axis so that the diagonal runs away from the
// centre: mirroring depends only on the cell's index along that axis, so neighbours still agree
// on their shared face diagonal (conforming).
TetMesh buildGridMesh(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                      const std::function<bool(int, int, int)>& inside,
                      const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& map) {
  const int n[3] = {static_cast<int>(x.size()) - 1, static_cast<int>(y.size()) - 1, static_cast<int>(z.size()) - 1};
  const std::vector<double>* axes[3] = {&x, &y, &z};
  auto gridIndex = [&](int i, int j, int k) { return i + (n[0] + 1) * (j + (n[1] + 1) * k); };
  std::vector<int> compact(static_cast<std::size_t>((n[0] + 1) * (n[1] + 1) * (n[2] + 1)), -1);
  TetMesh mesh;
  std::vector<std::array<int, 3>> gridOf;  // grid indices (i, j, k) of each mesh node
  auto nodeOf = [&](int i, int j, int k) {
    int& id = compact[static_cast<std::size_t>(gridIndex(i, j, k))];
    if (id < 0) {  // number nodes in order of first use: no unused nodes by construction
      id = static_cast<int>(mesh.nodes.size());
      gridOf.push_back({i, j, k});
      mesh.nodes.push_back(map(Eigen::Vector3d(x[static_cast<std::size_t>(i)], y[static_cast<std::size_t>(j)],
                                               z[static_cast<std::size_t>(k)])));
    }
    return id;
  };
  static const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (!inside(i, j, k)) continue;
        const int cell[3] = {i, j, k};
        bool mirror[3];
        int parity = 0;
        for (int a = 0; a < 3; ++a) {
          const auto& c = *axes[a];
          mirror[a] = c[static_cast<std::size_t>(cell[a])] + c[static_cast<std::size_t>(cell[a]) + 1] < 0.0;
          parity ^= mirror[a] ? 1 : 0;
        }
        for (int p = 0; p < 6; ++p) {
          int offset[3] = {0, 0, 0};
          std::array<int, 4> tet{};
          for (int v = 0; v < 4; ++v) {
            if (v > 0) offset[perms[p][v - 1]] = 1;
            int g[3];
            for (int a = 0; a < 3; ++a) g[a] = cell[a] + (mirror[a] ? 1 - offset[a] : offset[a]);
            tet[static_cast<std::size_t>(v)] = nodeOf(g[0], g[1], g[2]);
          }
          // det[e_p0, e_p0+e_p1, 1] = sign of the permutation (first three even); each mirror flips.
          if ((p >= 3) != (parity == 1)) std::swap(tet[2], tet[3]);
          mesh.tets.push_back(tet);
        }
      }
  // Centre the bounding box on the origin.
  Eigen::Vector3d lo = mesh.nodes.front(), hi = lo;
  for (const auto& p : mesh.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  for (auto& p : mesh.nodes) p -= centre;
  mesh.surface = extractSurface(mesh.tets);
  // A boundary face lies in a grid plane. On the grid's outer planes it is the body's outside; on
  // an inner plane the cell beyond it was masked out, so it lines a cavity (the only use of masks).
  for (const auto& f : mesh.surface)
    for (int a = 0; a < 3; ++a) {
      const int g = gridOf[static_cast<std::size_t>(f[0])][static_cast<std::size_t>(a)];
      if (gridOf[static_cast<std::size_t>(f[1])][static_cast<std::size_t>(a)] != g ||
          gridOf[static_cast<std::size_t>(f[2])][static_cast<std::size_t>(a)] != g)
        continue;
      if (g > 0 && g < n[a]) mesh.cavity.push_back(f);
      break;
    }
  validate(mesh);
  return mesh;
}

bool all(int, int, int) { return true; }

}  // namespace

int cellsAlong(double extent, double cellSize, int minCells) {
  requirePositive(cellSize, "cellSize");
  // The small slack keeps 0.05 / 0.01 at 5 cells instead of rounding 5.000000001 up to 6.
  const double cells = std::ceil(extent / cellSize - 1e-9);
  return std::max(minCells, static_cast<int>(std::min(cells, 1e6)));
}

TetMesh makeBox(const Eigen::Vector3d& size, const Eigen::Vector3i& cells) {
  for (int a = 0; a < 3; ++a) {
    requirePositive(size[a], "size");
    if (cells[a] < 1) throw InputError("", "cells", "every axis needs at least 1 cell");
  }
  return buildGridMesh(uniform(-0.5 * size.x(), 0.5 * size.x(), cells.x()),
                       uniform(-0.5 * size.y(), 0.5 * size.y(), cells.y()),
                       uniform(-0.5 * size.z(), 0.5 * size.z(), cells.z()), all,
                       [](const Eigen::Vector3d& p) { return p; });
}

TetMesh makeBox(const Eigen::Vector3d& size, double cellSize) {
  for (int a = 0; a < 3; ++a) requirePositive(size[a], "size");
  return makeBox(size, Eigen::Vector3i(cellsAlong(size.x(), cellSize, 1), cellsAlong(size.y(), cellSize, 1),
                                       cellsAlong(size.z(), cellSize, 1)));
}

TetMesh makeEllipsoid(const Eigen::Vector3d& radii, double cellSize) {
  for (int a = 0; a < 3; ++a) requirePositive(radii[a], "radii");
  // At least 2 cells per axis: with one the whole ball would be a single flattened cell.
  const Eigen::Vector3d r = radii;
  return buildGridMesh(uniform(-1, 1, cellsAlong(2 * r.x(), cellSize, 2)),
                       uniform(-1, 1, cellsAlong(2 * r.y(), cellSize, 2)),
                       uniform(-1, 1, cellsAlong(2 * r.z(), cellSize, 2)), all,
                       [r](const Eigen::Vector3d& u) { return Eigen::Vector3d(ballMap(u, 1.0).cwiseProduct(r)); });
}

TetMesh makeSphere(double radius, double cellSize) {
  requirePositive(radius, "radius");
  return makeEllipsoid(Eigen::Vector3d::Constant(radius), cellSize);
}

TetMesh makeCylinder(double radius, double height, double cellSize) {
  requirePositive(radius, "radius");
  requirePositive(height, "height");
  const int n = cellsAlong(2 * radius, cellSize, 2);
  return buildGridMesh(uniform(-1, 1, n), uniform(-1, 1, n),
                       uniform(-0.5 * height, 0.5 * height, cellsAlong(height, cellSize, 1)), all,
                       [radius](const Eigen::Vector3d& u) {
                         const Eigen::Vector3d d = ballMap(Eigen::Vector3d(u.x(), u.y(), 0.0), 1.0) * radius;
                         return Eigen::Vector3d(d.x(), d.y(), u.z());
                       });
}

TetMesh makeCurvedFruit(double length, double radius, double curvatureRadius, double cellSize, double tipRatio) {
  requirePositive(length, "length");
  requirePositive(radius, "radius");
  if (!(tipRatio > 0.0 && tipRatio <= 1.0)) throw InputError("", "tipRatio", "must be in (0, 1]");
  const bool straight = std::isinf(curvatureRadius) && curvatureRadius > 0;
  if (!straight) {
    requirePositive(curvatureRadius, "curvatureRadius");
    if (curvatureRadius < 2.0 * radius)
      throw InputError("", "curvatureRadius", "must be at least 2 * radius, or the inner side is crushed");
    if (length / curvatureRadius > kPi)
      throw InputError("", "curvatureRadius", "bends the fruit through more than 180 degrees");
  }
  const double half = 0.5 * length, taper = 1.0 - tipRatio * tipRatio;
  auto profile = [=](double s) {
    const double t2 = (s / half) * (s / half);
    return radius * std::sqrt(1.0 - taper * t2 * t2);
  };
  // Axial nodes graded with the local radius (cell length cellSize * r(s) / radius) so that
  // cells near the thin tips keep their shape: equal steps of G(s) = integral radius / r ds.
  const int samples = 2000;
  std::vector<double> g(samples + 1, 0.0);
  for (int i = 1; i <= samples; ++i) {
    const double s0 = half * (i - 1) / samples, s1 = half * i / samples;
    g[static_cast<std::size_t>(i)] = g[static_cast<std::size_t>(i) - 1] +
                                     0.5 * (s1 - s0) * (radius / profile(s0) + radius / profile(s1));
  }
  const int nHalf = cellsAlong(g.back(), cellSize, 2);
  std::vector<double> s(2 * static_cast<std::size_t>(nHalf) + 1, 0.0);
  for (int i = 1, k = 1; i <= nHalf; ++i) {
    const double target = g.back() * i / nHalf;
    while (k < samples && g[static_cast<std::size_t>(k)] < target) ++k;
    const double g0 = g[static_cast<std::size_t>(k) - 1], g1 = g[static_cast<std::size_t>(k)];
    const double sv = i == nHalf ? half : half * (k - 1 + (target - g0) / (g1 - g0)) / samples;
    s[static_cast<std::size_t>(nHalf + i)] = sv;
    s[static_cast<std::size_t>(nHalf - i)] = -sv;
  }
  const int n = cellsAlong(2 * radius, cellSize, 2);
  return buildGridMesh(s, uniform(-1, 1, n), uniform(-1, 1, n), all, [=](const Eigen::Vector3d& u) {
    // Straight body along x: disk cross-section of radius r(s), y and z across.
    const Eigen::Vector3d d = ballMap(Eigen::Vector3d(u.y(), u.z(), 0.0), 1.0) * profile(u.x());
    if (straight) return Eigen::Vector3d(u.x(), d.x(), d.y());
    // Arc length s along a circle of radius Rc about (0, Rc); y measured toward the centre.
    // Jacobian 1 - y / Rc > 0, and area-weighted it averages to 1, so volume is preserved.
    const double th = u.x() / curvatureRadius;
    return Eigen::Vector3d((curvatureRadius - d.x()) * std::sin(th),
                           curvatureRadius - (curvatureRadius - d.x()) * std::cos(th), d.y());
  });
}

TetMesh makeHollowBox(const Eigen::Vector3d& outerSize, double wall, double cellSize, bool openTop,
                      int minWallCells) {
  for (int a = 0; a < 3; ++a) requirePositive(outerSize[a], "outerSize");
  requirePositive(wall, "wall");
  if (2 * wall >= outerSize.minCoeff()) throw InputError("", "wall", "leaves no cavity inside outerSize");
  if (minWallCells < 1) throw InputError("", "minWallCells", "must be at least 1");
  const int w = std::max(minWallCells, cellsAlong(wall, cellSize, 1));
  std::vector<double> c[3];
  for (int a = 0; a < 3; ++a)
    c[a] = walled(0.5 * outerSize[a], wall, w, cellsAlong(outerSize[a] - 2 * wall, cellSize, 1));
  const int n[3] = {static_cast<int>(c[0].size()) - 1, static_cast<int>(c[1].size()) - 1,
                    static_cast<int>(c[2].size()) - 1};
  auto inWall = [&](int i, int a) { return i < w || i >= n[a] - w; };
  return buildGridMesh(
      c[0], c[1], c[2],
      [&](int i, int j, int k) {
        const bool side = inWall(i, 0) || inWall(j, 1);
        return side || k < w || (!openTop && k >= n[2] - w);
      },
      [](const Eigen::Vector3d& p) { return p; });
}

TetMesh makeHollowCylinder(double outerRadius, double height, double wall, double cellSize, bool openTop,
                           int minWallCells) {
  requirePositive(outerRadius, "outerRadius");
  requirePositive(height, "height");
  requirePositive(wall, "wall");
  if (wall >= outerRadius || 2 * wall >= height) throw InputError("", "wall", "leaves no cavity inside");
  if (minWallCells < 1) throw InputError("", "minWallCells", "must be at least 1");
  const int w = std::max(minWallCells, cellsAlong(wall, cellSize, 1));
  const double rhoIn = (outerRadius - wall) / outerRadius;
  // Logical square: w rings for the wall, which ballMap keeps circular (rho >= rhoIn).
  const std::vector<double> xy = walled(1.0, 1.0 - rhoIn, w, cellsAlong(2 * (outerRadius - wall), cellSize, 2));
  const std::vector<double> z = walled(0.5 * height, wall, w, cellsAlong(height - 2 * wall, cellSize, 1));
  const int nxy = static_cast<int>(xy.size()) - 1, nz = static_cast<int>(z.size()) - 1;
  return buildGridMesh(
      xy, xy, z,
      [&](int i, int j, int k) {
        const bool side = i < w || i >= nxy - w || j < w || j >= nxy - w;
        return side || k < w || (!openTop && k >= nz - w);
      },
      [=](const Eigen::Vector3d& u) {
        const Eigen::Vector3d d = ballMap(Eigen::Vector3d(u.x(), u.y(), 0.0), rhoIn) * outerRadius;
        return Eigen::Vector3d(d.x(), d.y(), u.z());
      });
}

}  // namespace twin
