#pragma once
// The contact cells of one tactile frame: the pressed points of a coarse lattice over the contact
// box, each with the gel's in-plane displacement there. Outside the contact a marker moves with the
// nearest cell's displacement, decayed with distance (gelsight_model.h), so every marker outside
// asks for its nearest cell. Searched ring by ring around the marker's lattice position instead
// of over every cell: in the grasp the lattice holds about 900 cells per pad and a frame asks 63
// times.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace twin {

class ContactCells {
 public:
  struct Cell {
    double x_mm, y_mm;      ///< where the cell is, in the pad frame G
    Eigen::Vector2d shift;  ///< the gel's displacement there (mm)
  };

  /// Starts a frame's lattice of nu x nv points, spaced `spacing_mm` in x and y: point (i, j) lies
  /// at about (x0 + i s, y0 - j s), as pixel columns grow with x and rows with -y.
  void reset(int nu, int nv, double x0_mm, double y0_mm, double spacing_mm);
  /// Adds the cell at lattice point (i, j), at (x, y) as the caller computes it (within a hundredth
  /// of the spacing of the lattice's own position), in row-major order (j, then i).
  void add(int i, int j, double x_mm, double y_mm, const Eigen::Vector2d& shift);
  bool empty() const { return cells_.empty(); }
  const std::vector<Cell>& cells() const { return cells_; }

  /// The cell nearest to (x, y) (mm) and its squared distance: the same cell, and the same bits,
  /// as scanning every cell in order with a strict comparison (of equally near cells, the first
  /// added). Null when there is no cell.
  const Cell* nearest(double x_mm, double y_mm, double& distance2_mm2) const;

 private:
  int nu_ = 0, nv_ = 0;
  double x0_ = 0, y0_ = 0, spacing_ = 1;
  std::vector<Cell> cells_;
  std::vector<std::int32_t> at_;  // per lattice point: index into cells_, or -1
};

}  // namespace twin
