// Periodic box under homogeneous simple shear with Lees-Edwards boundaries
// (sliding images): flow x, gradient y, vorticity z. The image of the box
// above (below) is displaced by +offset (-offset) in x and moves at +Ly
// gammaDot (-Ly gammaDot). This is equivalent to the paper's box tilted with
// the flow and flipped from strain +0.5 to -0.5: both describe the same
// periodic lattice of images; offset = strain Ly mod Lx.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace demShear {

using Vec3 = Eigen::Vector3d;

struct LeesEdwardsBox {
  Vec3 L{1.0, 1.0, 1.0};  ///< edge lengths [d]
  double gammaDot = 0.0;  ///< shear rate [1/t0]
  double strain = 0.0;    ///< accumulated strain gammaDot t [-]

  double volume() const noexcept { return L.x() * L.y() * L.z(); }
  /// x displacement of the image above, in [0, Lx)
  double offset() const noexcept {
    const double o = std::fmod(strain * L.y(), L.x());
    return o < 0.0 ? o + L.x() : o;
  }
  /// Velocity of the image above relative to the box [d/t0]
  double imageVelocity() const noexcept { return gammaDot * L.y(); }

  /// x - L round(x/L) for |x| < 2L, without a libm call (hot loops)
  static double centred(double x, double L) noexcept {
    if (x > 0.5 * L) x -= L;
    if (x > 0.5 * L) x -= L;
    if (x < -0.5 * L) x += L;
    if (x < -0.5 * L) x += L;
    return x;
  }

  /// The difference (dx, dy, dz) = r_i - r_j of two particles inside the box
  /// made the minimum-image separation, in place, and dvx the velocity to add
  /// to v_j to get the velocity of the image of j nearest to i. `off` is
  /// offset(), passed in by loops over pairs. (Scalars: the hot loops keep
  /// them in registers.)
  void minimumImage(double& dx, double& dy, double& dz, double& dvx, double off) const noexcept {
    dvx = 0.0;
    // y first: crossing the sheared boundary shifts x and vx
    if (dy > 0.5 * L.y()) {
      dy -= L.y();
      dx -= off;
      dvx = imageVelocity();  // j's image sits above: moves faster
    } else if (dy < -0.5 * L.y()) {
      dy += L.y();
      dx += off;
      dvx = -imageVelocity();
    }
    dx = centred(dx, L.x());
    dz = centred(dz, L.z());
  }

  /// Minimum-image separation r_i - r_j of two particles inside the box and
  /// the velocity to add to v_j to get the velocity of the image of j that
  /// is nearest to i. `off` is offset(), passed in by loops over pairs.
  void minimumImage(const Vec3& ri, const Vec3& rj, Vec3& rij, double& dvx, double off) const noexcept {
    double dx = ri.x() - rj.x(), dy = ri.y() - rj.y(), dz = ri.z() - rj.z();
    minimumImage(dx, dy, dz, dvx, off);
    rij = Vec3(dx, dy, dz);
  }
  void minimumImage(const Vec3& ri, const Vec3& rj, Vec3& rij, double& dvx) const noexcept {
    minimumImage(ri, rj, rij, dvx, offset());
  }

  /// x - L floor(x/L): into [0, L); a subtraction for |x| < 2L (a particle
  /// moves far less than a box length per step), no division (hot loops)
  static double intoBox(double x, double L) noexcept {
    if (x >= L) {
      x -= L;
    } else if (x < 0.0) {
      x += L;
    }
    return (x >= L || x < 0.0) ? x - L * std::floor(x / L) : x;
  }

  /// Map a particle back into the box; crossing y changes its x by the
  /// offset and its vx by the image velocity. `off` is offset(), passed in
  /// by loops over particles.
  void wrap(Vec3& r, double& vx, double off) const noexcept {
    if (r.y() >= L.y()) {
      r.y() -= L.y();
      r.x() -= off;
      vx -= imageVelocity();
    } else if (r.y() < 0.0) {
      r.y() += L.y();
      r.x() += off;
      vx += imageVelocity();
    }
    r.x() = intoBox(r.x(), L.x());
    r.z() = intoBox(r.z(), L.z());
  }
  void wrap(Vec3& r, double& vx) const noexcept { wrap(r, vx, offset()); }

  /// Affine streaming velocity at height y, zero at the box centre
  double streaming(double y) const noexcept { return gammaDot * (y - 0.5 * L.y()); }
};

}  // namespace demShear
