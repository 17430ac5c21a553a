#include "go2_sim_bullet/leg_ik.h"

#include <algorithm>
#include <cmath>

namespace go2_sim_bullet {

Eigen::Vector3d LegIk::forward(const Eigen::Vector3d& q) const {
  const double l1 = g_.thigh_m, l2 = g_.calf_m, d = g_.lateral_m;
  // Foot in the thigh's sagittal plane (x forward, z up), then hip roll about x.
  const double x = -l1 * std::sin(q[1]) - l2 * std::sin(q[1] + q[2]);
  const double z = -l1 * std::cos(q[1]) - l2 * std::cos(q[1] + q[2]);
  const double c = std::cos(q[0]), s = std::sin(q[0]);
  return g_.hip_m + Eigen::Vector3d(x, d * c - z * s, d * s + z * c);
}

bool LegIk::inverse(const Eigen::Vector3d& p_m, Eigen::Vector3d* q) const {
  const double l1 = g_.thigh_m, l2 = g_.calf_m, d = g_.lateral_m;
  const Eigen::Vector3d p = p_m - g_.hip_m;
  bool ok = true;
  double r2 = p.y() * p.y() + p.z() * p.z();
  if (r2 < d * d + 1e-6) {
    r2 = d * d + 1e-6;
    ok = false;
  }
  const double L = std::sqrt(r2 - d * d);  // leg length projected on the sagittal plane
  (*q)[0] = std::atan2(p.z(), p.y()) - std::atan2(-L, d);
  (*q)[0] = std::atan2(std::sin((*q)[0]), std::cos((*q)[0]));
  const double reach2 = p.x() * p.x() + L * L;
  double c3 = (reach2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (c3 > 1.0 || c3 < -1.0) {
    ok = false;
    c3 = std::clamp(c3, -1.0, 1.0);
  }
  (*q)[2] = -std::acos(c3);
  (*q)[1] = std::atan2(-p.x(), L) - std::atan2(l2 * std::sin((*q)[2]), l1 + l2 * std::cos((*q)[2]));
  return ok;
}

Eigen::Matrix3d LegIk::jacobian(const Eigen::Vector3d& q) const {
  const double l1 = g_.thigh_m, l2 = g_.calf_m, d = g_.lateral_m;
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  const double z = -l1 * c2 - l2 * c23;
  const double dx2 = -l1 * c2 - l2 * c23, dx3 = -l2 * c23;
  const double dz2 = l1 * s2 + l2 * s23, dz3 = l2 * s23;
  const double c = std::cos(q[0]), s = std::sin(q[0]);
  Eigen::Matrix3d J;
  J << 0.0, dx2, dx3,                      //
      -d * s - z * c, -dz2 * s, -dz3 * s,  //
      d * c - z * s, dz2 * c, dz3 * c;
  return J;
}

}  // namespace go2_sim_bullet
