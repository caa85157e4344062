// UGV contact: velocity projection against the clearance gradient.
#include "ugv_contact.hpp"

namespace marsupial::sim {

Eigen::Vector2d WithoutInwardVelocity(const UgvClearance& clearance,
                                      const Eigen::Vector2d& p,
                                      const Eigen::Vector2d& v_WG,
                                      double contact,
                                      double h,
                                      bool* touching) {
  const double d = clearance(p);
  if (touching != nullptr) *touching = d <= contact;
  if (d > contact) return v_WG;
  const Eigen::Vector2d dx(h, 0.0);
  const Eigen::Vector2d dy(0.0, h);
  const Eigen::Vector2d gradient((clearance(p + dx) - clearance(p - dx)) / (2.0 * h),
                                 (clearance(p + dy) - clearance(p - dy)) / (2.0 * h));
  const double norm = gradient.norm();
  if (norm < 1e-9) return d > 0.0 ? v_WG : Eigen::Vector2d::Zero();
  // The gradient points away from the obstacle: keep only motion that does not go against it.
  const Eigen::Vector2d away = gradient / norm;
  const double inward = v_WG.dot(away);
  return inward < 0.0 ? Eigen::Vector2d(v_WG - inward * away) : v_WG;
}

}  // namespace marsupial::sim
