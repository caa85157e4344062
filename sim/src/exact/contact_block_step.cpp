// ExactChain's block steps: a few pressed voxel contacts solved together through the mobility
// of their elements.
#include <algorithm>

#include <Eigen/Geometry>

#include "marsupial/sim/exact_chain.hpp"

#include "chain_rows.hpp"
#include "coulomb_block.hpp"

namespace marsupial::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Contacts deeper than this are pushed out by the gradient iterations alone [m].
constexpr double kBlockDepth = 0.002;

Matrix3d Skew(const Vector3d& v) {
  Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

}  // namespace

bool ExactChain::SelectBlock(double h, bool* reuse_out) {
  // The block: contacts that push now or would after the gradient step, if they are few voxel
  // contacts none of them deep inside (ground contacts, one per joint along one normal, settle
  // within a few gradient iterations). The elements' mobility can be reused when it was built
  // for every one of their elements (at any points on them).
  const int n = size();
  block_now_.clear();
  block_index_.clear();
  bool apart = false;  // A contact the block does not take.
  bool reuse = block_h_ == h && block_elements_ == n;
  std::size_t k = 0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (contact_impulse_[c].squaredNorm() == 0.0 && contact_next_[c].squaredNorm() == 0.0) continue;
    apart = apart || contacts_[c].ground || contact_gap_[c] < -kBlockDepth ||
            static_cast<int>(block_now_.size()) == kBlockContactsMax;
    if (apart) break;
    block_now_.push_back(static_cast<int>(c));
    const int from_b = contacts_[c].element_from_b;
    while (k < block_from_b_.size() && block_from_b_[k] < from_b) ++k;
    const bool found = k < block_from_b_.size() && block_from_b_[k] == from_b;
    block_index_.push_back(found ? static_cast<int>(k) : -1);
    reuse = reuse && found;
  }
  *reuse_out = reuse;
  return !apart && !block_now_.empty();
}

void ExactChain::BuildBlock(double h) {
  // Column 6q + k of the mobility: the velocity and angular velocity of every element of the
  // block for a unit impulse (k < 3) or angular impulse (k >= 3) on its element q, one re-solve
  // each.
  const int n = size();
  block_from_b_.clear();
  for (const int c : block_now_) {
    const int from_b = contacts_[c].element_from_b;
    if (block_from_b_.empty() || block_from_b_.back() != from_b) block_from_b_.push_back(from_b);
  }
  const auto e = static_cast<Eigen::Index>(block_from_b_.size());
  block_mobility_.assign(static_cast<std::size_t>(36 * e * e), 0.0);
  for (int q = 0; q < e; ++q) {
    const int at = n - 1 - block_from_b_[q];
    for (int k = 0; k < 6; ++k) {
      const Vector3d unit = Vector3d::Unit(k % 3);
      std::fill(rhs_.begin(), rhs_.end(), Vector3d::Zero());
      if (k < 3) {
        AddImpulse(at, Vector3d::Zero(), unit);
      } else {
        rhs_[SpinRow(at)] += unit;
      }
      Solve();
      BackSubstitute();
      ++contact_solves_;
      double* column = block_mobility_.data() + static_cast<std::ptrdiff_t>(6 * e) * (6 * q + k);
      for (int p = 0; p < e; ++p) {
        const int i = n - 1 - block_from_b_[p];
        const Vector3d own = i == at && k < 3 ? unit : Vector3d::Zero();
        const Vector3d v = minv_[i] * (sol_[ImpulseRow(i)] - sol_[ImpulseRow(i + 1)] + own);
        const Vector3d& w = sol_[SpinRow(i)];
        for (int r = 0; r < 3; ++r) {
          column[6 * p + r] = v[r];
          column[6 * p + 3 + r] = w[r];
        }
      }
    }
  }
  for (std::size_t j = 0; j < block_now_.size(); ++j) {
    const int from_b = contacts_[block_now_[j]].element_from_b;
    block_index_[j] =
        static_cast<int>(std::lower_bound(block_from_b_.begin(), block_from_b_.end(), from_b) -
                         block_from_b_.begin());
  }
  block_h_ = h;
  block_elements_ = n;
}

bool ExactChain::BlockStep(double h, double friction, bool reuse) {
  const int n = size();
  const auto m = static_cast<Eigen::Index>(block_now_.size());
  BlockVector error(3 * m);
  BlockVector impulse(3 * m);
  block_normals_.resize(block_now_.size());
  for (Eigen::Index j = 0; j < m; ++j) {
    const int c = block_now_[j];
    const int i = n - 1 - contacts_[c].element_from_b;
    const Vector3d& normal = contacts_[c].n_W;
    error.segment<3>(3 * j) = ContactVelocity(c, i) - contact_target_[c] * normal;
    impulse.segment<3>(3 * j) = contact_impulse_[c];
    block_normals_[j] = normal;
  }
  if (!reuse) BuildBlock(h);
  if (!reuse || block_w_contacts_ != block_now_) {
    AssembleBlock();
    block_w_contacts_ = block_now_;
  }
  const Eigen::Map<const Eigen::MatrixXd> w(block_w_.data(), 3 * m, 3 * m);
  // Each contact starts in the state found last for one of the same element and direction.
  CoulombStates states;
  states.fill(CoulombState::kUnknown);
  for (Eigen::Index j = 0; j < m; ++j) {
    const ChainContact& now = contacts_[block_now_[j]];
    for (std::size_t k = 0; k < block_last_.size(); ++k) {
      if (block_last_[k].element_from_b == now.element_from_b &&
          block_last_[k].n_W.dot(now.n_W) >= kSameContactDirection) {
        states[j] = static_cast<CoulombState>(block_last_state_[k]);
        break;
      }
    }
  }
  const BlockVector free_error = error - w * impulse;
  const bool settled = SolveCoulombBlock(
      w, free_error, block_normals_, friction, 0.1 * kContactVelocityTolerance, &impulse, &states);
  if (!settled) return false;
  block_last_.resize(block_now_.size());
  block_last_state_.resize(block_now_.size());
  for (Eigen::Index j = 0; j < m; ++j) {
    contact_impulse_[block_now_[j]] = impulse.segment<3>(3 * j);
    block_last_[j] = contacts_[block_now_[j]];
    block_last_state_[j] = static_cast<signed char>(states[j]);
  }
  return true;
}

void ExactChain::AssembleBlock() {
  // W's block (c, j) = [I, -[r_c]x] M(element of c, element of j) [I; [r_j]x]; M is symmetric,
  // so W is too and only c >= j is formed.
  const auto m = static_cast<Eigen::Index>(block_now_.size());
  const auto e = static_cast<Eigen::Index>(block_from_b_.size());
  const Eigen::Map<const Eigen::MatrixXd> mobility(block_mobility_.data(), 6 * e, 6 * e);
  block_w_.resize(static_cast<std::size_t>(9 * m * m));
  Eigen::Map<Eigen::MatrixXd> w(block_w_.data(), 3 * m, 3 * m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Matrix3d arm_j = Skew(contact_arm_[block_now_[j]]);
    const Eigen::Index q = Eigen::Index{6} * block_index_[j];
    for (Eigen::Index c = j; c < m; ++c) {
      const Eigen::Index p = Eigen::Index{6} * block_index_[c];
      // Velocity and spin of c's element for a unit impulse at j's point.
      const Matrix3d velocity = mobility.block<3, 3>(p, q) + mobility.block<3, 3>(p, q + 3) * arm_j;
      const Matrix3d spin =
          mobility.block<3, 3>(p + 3, q) + mobility.block<3, 3>(p + 3, q + 3) * arm_j;
      const Matrix3d block = velocity - Skew(contact_arm_[block_now_[c]]) * spin;
      w.block<3, 3>(3 * c, 3 * j) = block;
      if (c != j) w.block<3, 3>(3 * j, 3 * c) = block.transpose();
    }
  }
}

}  // namespace marsupial::sim
