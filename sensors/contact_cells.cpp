#include "sensors/contact_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace twin {

void ContactCells::reset(int nu, int nv, double x0_mm, double y0_mm, double spacing_mm) {
  TWIN_DEMAND(nu >= 0 && nv >= 0 && spacing_mm > 0, "contact cell lattice needs a size >= 0 and a spacing > 0");
  nu_ = nu;
  nv_ = nv;
  x0_ = x0_mm;
  y0_ = y0_mm;
  spacing_ = spacing_mm;
  cells_.clear();
  at_.assign(static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv), -1);
}

void ContactCells::add(int i, int j, double x_mm, double y_mm, const Eigen::Vector2d& shift) {
  TWIN_DEMAND(i >= 0 && i < nu_ && j >= 0 && j < nv_, "contact cell outside its lattice");
  at_[static_cast<std::size_t>(j) * nu_ + i] = static_cast<std::int32_t>(cells_.size());
  cells_.push_back({x_mm, y_mm, shift});
}

const ContactCells::Cell* ContactCells::nearest(double x, double y, double& distance2) const {
  distance2 = std::numeric_limits<double>::infinity();
  if (cells_.empty()) return nullptr;
  // The point's lattice coordinates, and the lattice point nearest to it. Every lattice point on
  // ring r (Chebyshev distance r from that point) is at least r - 1/2 spacings from (x, y) in x or
  // in y, also where the point was clamped onto the lattice: the clamp only moves it toward the
  // lattice. 0.01 more covers the rounding of the cells' positions.
  const double fi = (x - x0_) / spacing_, fj = (y0_ - y) / spacing_;
  const auto nearestIndex = [](double f, int n) {
    if (!(f > 0)) return 0;  // also NaN
    return f >= n - 1 ? n - 1 : static_cast<int>(std::lround(f));
  };
  const int ci = nearestIndex(fi, nu_), cj = nearestIndex(fj, nv_);
  const int r_max = std::max({ci, nu_ - 1 - ci, cj, nv_ - 1 - cj});
  std::int32_t best = -1;
  const auto visit = [&](int i, int j) {
    const std::int32_t k = at_[static_cast<std::size_t>(j) * nu_ + i];
    if (k < 0) return;
    const Cell& c = cells_[static_cast<std::size_t>(k)];
    const double r2 = (c.x_mm - x) * (c.x_mm - x) + (c.y_mm - y) * (c.y_mm - y);
    if (r2 < distance2 || (r2 == distance2 && k < best)) {
      distance2 = r2;
      best = k;
    }
  };
  for (int r = 0; r <= r_max; ++r) {
    const double reach = std::max(0.0, r - 0.51) * spacing_;
    if (best >= 0 && distance2 < reach * reach) break;  // nothing on this ring or beyond is as near
    const int j0 = std::max(0, cj - r), j1 = std::min(nv_ - 1, cj + r);
    const int i0 = std::max(0, ci - r), i1 = std::min(nu_ - 1, ci + r);
    for (int j = j0; j <= j1; ++j) {
      if (j == cj - r || j == cj + r) {
        for (int i = i0; i <= i1; ++i) visit(i, j);
      } else {
        if (ci - r >= 0) visit(ci - r, j);
        if (r > 0 && ci + r < nu_) visit(ci + r, j);
      }
    }
  }
  return best >= 0 ? &cells_[static_cast<std::size_t>(best)] : nullptr;
}

}  // namespace twin
