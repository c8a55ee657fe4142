// Particles binned into cells at least `range` wide in the Lees-Edwards box,
// and for each particle the cells that can hold a partner within `range`:
// the one place that knows the sheared boundary's cells. Used by the Verlet
// list and by the velocity correlation.
//
// Across the sheared boundary the row above (below) the box is the bottom
// (top) row displaced by +offset (-offset) in x, so the x range of candidate
// cells there is shifted accordingly (4 cells instead of 3).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "Box.hpp"
#include "Particles.hpp"

namespace demShear {

class CellGrid {
 public:
  CellGrid(const Particles& p, const LeesEdwardsBox& box, double range)
      : nx_(std::max(1, int(box.L.x() / range))),
        ny_(std::max(1, int(box.L.y() / range))),
        nz_(std::max(1, int(box.L.z() / range))),
        cwx_(box.L.x() / nx_), cwy_(box.L.y() / ny_), cwz_(box.L.z() / nz_),
        offset_(box.offset()) {
    // counting sort: deterministic order
    const std::size_t n = p.size();
    std::vector<std::size_t> cellOf(n);
    start_.assign(std::size_t(nx_) * ny_ * nz_ + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      cellOf[i] = cellOfPosition(p.x[i], p.y[i], p.z[i]);
      ++start_[cellOf[i] + 1];
    }
    for (std::size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
    items_.resize(n);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) items_[fill[cellOf[i]]++] = std::uint32_t(i);
  }

  /// The cells that can hold a particle within `range` of position (x, y, z),
  /// sorted, without duplicates
  void candidateCells(double x, double y, double z, std::vector<std::size_t>& cells) const {
    int cx, cy, cz;
    coordinates(x, y, z, cx, cy, cz);
    cells.clear();
    for (int dy = -1; dy <= 1; ++dy) {
      int yy = cy + dy;
      double shift = 0.0;  // x displacement of that row's image
      if (yy < 0) { yy += ny_; shift = -offset_; }
      if (yy >= ny_) { yy -= ny_; shift = offset_; }
      // candidate x cells: images at x_j + shift within [x_i - cwx*1.x, ...]
      const int lo = int(std::floor(((cx - 1) * cwx_ - shift) / cwx_));
      const int hi = int(std::floor(((cx + 2) * cwx_ - shift) / cwx_ - 1e-12));
      for (int xx = lo; xx <= hi; ++xx) {
        const int wx = ((xx % nx_) + nx_) % nx_;
        for (int dz = -1; dz <= 1; ++dz) {
          const int wz = ((cz + dz) % nz_ + nz_) % nz_;
          cells.push_back(index(wx, yy, wz));
        }
      }
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  }

  /// body(j, rij) for every particle j of the candidate cells of particle i
  /// that accept(j) takes, rij = r_i - r_j its minimum-image separation (box:
  /// the one the grid was built for); `cells` is scratch space
  template <class Accept, class Body>
  void forEachCandidate(const Particles& p, const LeesEdwardsBox& box, std::size_t i,
                        std::vector<std::size_t>& cells, Accept accept, Body body) const {
    const Vec3 ri = p.position(i);
    candidateCells(p.x[i], p.y[i], p.z[i], cells);
    for (std::size_t c : cells)
      for (const std::uint32_t* k = begin(c); k != end(c); ++k) {
        const std::size_t j = *k;
        if (j == i || !accept(j)) continue;
        Vec3 rij;
        double dvx;
        box.minimumImage(ri, p.position(j), rij, dvx, offset_);
        body(j, rij);
      }
  }

  /// forEachCandidate for the particles j > i: each pair once
  template <class Body>
  void forEachLaterCandidate(const Particles& p, const LeesEdwardsBox& box, std::size_t i,
                             std::vector<std::size_t>& cells, Body body) const {
    forEachCandidate(p, box, i, cells, [i](std::size_t j) { return j > i; }, body);
  }

  /// Number of cells; the cells are numbered x fastest, then y, then z
  std::size_t cells() const { return start_.size() - 1; }
  /// The particles of cell c: [begin, end)
  const std::uint32_t* begin(std::size_t c) const { return items_.data() + start_[c]; }
  const std::uint32_t* end(std::size_t c) const { return items_.data() + start_[c + 1]; }

 private:
  std::size_t index(int cx, int cy, int cz) const {
    return (std::size_t(cz) * ny_ + cy) * nx_ + cx;
  }
  void coordinates(double x, double y, double z, int& cx, int& cy, int& cz) const {
    cx = std::min(nx_ - 1, int(x / cwx_));
    cy = std::min(ny_ - 1, int(y / cwy_));
    cz = std::min(nz_ - 1, int(z / cwz_));
  }
  std::size_t cellOfPosition(double x, double y, double z) const {
    int cx, cy, cz;
    coordinates(x, y, z, cx, cy, cz);
    return index(cx, cy, cz);
  }

  int nx_, ny_, nz_;
  double cwx_, cwy_, cwz_;
  double offset_;
  std::vector<std::uint32_t> start_, items_;
};

}  // namespace demShear
