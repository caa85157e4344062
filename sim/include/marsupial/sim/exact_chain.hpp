// ExactChain: a tether of rigid rod elements joined by ball joints, stepped by a linear-time solve.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "marsupial/mission/tether_config.hpp"

namespace marsupial::sim {

/// How the joints are kept closed against the drift of each step.
enum class JointStabilisation {
  kProjection,  ///< Positions projected back onto the joints (gaps below projection_tolerance).
  kBaumgarte,   ///< A velocity bias of erp x gap / step, as ODE does (gaps O(step^2)).
};

/// Physical and numerical parameters of the exact chain, SI units.
struct ExactChainParams {
  double linear_density = 0.01 / 0.15;  ///< Mass per length [kg/m], > 0.
  double radius = 0.004;                ///< Capsule radius [m], > 0 (inertia).
  double joint_damping = 0.05;    ///< Inner joints, on relative angular velocity [N m s/rad], >= 0.
  double joint_stiffness = 0.01;  ///< Inner joints, bending about straight [N m/rad], >= 0.
  /// Damping of the element at end A spinning about its own axis [N m s/rad], >= 0: an outlet
  /// that holds the tether's twist (0: a free pivot).
  double end_a_twist_damping = 0.0;
  /// Drag on each element's velocity per length [N s/m^2], >= 0; zero at rest, so it leaves
  /// equilibria unchanged (a settling aid; 0 in simulations).
  double drag = 0.0;
  double element_length = 0.15;  ///< Nominal element length [m], > 0.
  /// Rest lengths of the tether's elements counted from end B [m], each > 0: the element at end
  /// A splits and merges at their boundaries, so the chain's joints stay at the tether's own.
  /// Beyond the list (or with it empty), element_length.
  std::vector<double> rest_lengths_from_b;
  /// The element at end A merges into its neighbour below this times its nominal length (the
  /// rest length of the tether element it starts), in (0, 1).
  double min_element_ratio = 0.5;
  /// The element at end A splits off a piece of its nominal length once what is left is longer
  /// than (max_element_ratio - 1) times the next nominal length; >= 1 + min ratio.
  double max_element_ratio = 2.0;
  JointStabilisation stabilisation = JointStabilisation::kProjection;
  double erp = 0.2;  ///< Fraction of a gap removed per step under kBaumgarte, in (0, 1].
  /// Under kProjection, the positions are projected once a joint gap exceeds this [m], >= 0;
  /// smaller gaps are closed through the next step's velocity.
  double projection_tolerance = 0.0;
  double step_safety = 0.8;  ///< Fraction of the tension stability limit used as step, in (0, 1].
  double max_step_s = 0.01;  ///< Longest step, for accuracy [s], > 0.
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -kGravity);  ///< [m/s^2].

  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
};

/// The parameters of a tether as configured for the simulator.
ExactChainParams ExactChainParamsFrom(const TetherConfig& tether);

/// The motion of one end body at the chain's anchor over one call of Step, world frame W.
struct ChainEnd {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< Anchor position at the start [m].
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< Anchor velocity at the start [m/s].
  /// Anchor acceleration from everything but the tether (gravity, thrust, wheels) [m/s^2].
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  /// Anchor velocity change per unit impulse applied at the anchor [1/kg]: the inverse of the
  /// body's effective mass there, (1/m) I - [r]x I_W^-1 [r]x; zero for an end held on its path.
  Eigen::Matrix3d mobility = Eigen::Matrix3d::Zero();
};

/// Two contacts of one element whose normals' cosine is at least this (10 degrees) push the
/// same way: one is kept, and one starts from the other's force of the last Step.
inline constexpr double kSameContactDirection = 0.985;

/// A point of an element that touches (or may touch within the step) the ground or a voxel.
struct ChainContact {
  int element_from_b = 0;  ///< Element index counted from end B (0 = the element at end B).
  double s = 0.0;          ///< Point on the element's axis from its centre [m], in [-l/2, l/2].
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  ///< Unit normal out of the obstacle.
  double distance = 0.0;  ///< Gap between the capsule surface and the obstacle [m], < 0 inside.
  /// On the ground plane, not a voxel cube: a contact starts from the force of the last Step's
  /// contact of the same element, kind and direction.
  bool ground = true;
};

enum class ChainStepStatus {
  kOk,        ///< Stepped; joints closed.
  kDiverged,  ///< The state became non-finite or a joint opened; the chain is unusable.
};

/// What one call of Step did.
struct ChainStepResult {
  ChainStepStatus status = ChainStepStatus::kOk;
  Eigen::Vector3d f_W_a = Eigen::Vector3d::Zero();  ///< Mean force of the tether on end A [N].
  Eigen::Vector3d f_W_b = Eigen::Vector3d::Zero();  ///< Mean force of the tether on end B [N].
  int substeps = 0;                                 ///< Solves done.
  int contacts = 0;                                 ///< Contacts that pushed in the last solve.
  int contact_solves = 0;  ///< Re-solves of the chain the contacts took, over all sub-steps.
  double step_s = 0.0;     ///< Step used by each solve [s].
  double max_gap = 0.0;    ///< Largest joint gap after the step [m].
};

/// A chain of N capsules (end A = element 0's first joint, end B = element N-1's last joint).
///
/// Each step solves, in O(N), one block-banded system in the element angular velocities and the
/// joint impulses (Baraff 1996, linear-time dynamics using Lagrange multipliers, specialised to a
/// chain), with implicit joint damping and drag and with the end bodies' mobility included, then
/// projects the positions back onto the joint constraints.
class ExactChain {
 public:
  /// A chain at rest through `p_W_joints` (N + 1 points, end A first); throws InputError for bad
  /// parameters, fewer than two points or coincident points.
  ExactChain(const ExactChainParams& params, const std::vector<Eigen::Vector3d>& p_W_joints);

  /// Advances by `dt` [s] > 0, sub-stepping below the stability limit; `payout_rate` [m/s] grows
  /// (or, negative, shrinks) the tether at end A. `contacts` (gaps measured at the start) are
  /// solved with Coulomb friction `friction` as speculative constraints: a contact with gap d
  /// lets its point approach by at most d over the Step.
  ChainStepResult Step(double dt,
                       const ChainEnd& a,
                       const ChainEnd& b,
                       double payout_rate = 0.0,
                       const std::vector<ChainContact>& contacts = {},
                       double friction = 0.0);

  /// The step Step uses: step_safety times the stability limit for the tensions of the last
  /// solve, at most max_step_s [s].
  double StableStep() const { return stable_step_; }

  int size() const { return static_cast<int>(l_.size()); }  ///< Elements.
  double length() const;                                    ///< Total length [m].
  const ExactChainParams& params() const { return params_; }

  /// Joint j in [0, N] as placed by its elements (j = 0 and N: the anchors) [m].
  Eigen::Vector3d JointPosition(int j) const;
  /// Constraint force at joint j during the last solve, on the element after it [N].
  const Eigen::Vector3d& JointForce(int j) const { return force_[j]; }
  double Tension(int j) const { return force_[j].norm(); }  ///< [N].

  const Eigen::Vector3d& center(int i) const { return c_[i]; }    ///< Element centre [m].
  const Eigen::Vector3d& velocity(int i) const { return v_[i]; }  ///< Centre velocity [m/s].
  const Eigen::Vector3d& angular_velocity(int i) const { return w_[i]; }  ///< [rad/s].
  const Eigen::Quaterniond& orientation(int i) const { return q_[i]; }    ///< Axis = body z.
  double element_length(int i) const { return l_[i]; }                    ///< [m].
  double mass(int i) const { return m_[i]; }                              ///< [kg].
  /// Moment of inertia about an axis through the centre across the element [kg m^2].
  double transverse_inertia(int i) const { return inertia_t_[i]; }
  double axial_inertia(int i) const { return inertia_a_[i]; }  ///< About its axis [kg m^2].
  Eigen::Vector3d axis(int i) const;  ///< Unit vector from the element's first to last joint.

  /// Sets an element's velocity; the next step removes what breaks the joints.
  void SetVelocity(int i, const Eigen::Vector3d& v_W, const Eigen::Vector3d& w_W);

  double KineticEnergy() const;    ///< [J].
  double PotentialEnergy() const;  ///< Gravity plus joint springs [J].

 private:
  void SubStep(double h, double payout_rate, double friction);
  void BuildSystem(double h, double payout_rate);
  void Factor(double h);
  void Solve();
  void BackSubstitute();
  void WarmStart(const std::vector<ChainContact>& contacts);
  void PrepareContacts(double h);
  void AddImpulse(int i, const Eigen::Vector3d& arm, const Eigen::Vector3d& impulse);
  void AddContactImpulses();
  // Velocity of contact c's point on element i after the last solve [m/s].
  Eigen::Vector3d ContactVelocity(std::size_t c, int i) const;
  // Whether the block of pressed contacts may be solved; `reuse`: with the kept mobility.
  bool SelectBlock(double h, bool* reuse);
  void BuildBlock(double h);
  bool BlockStep(double h, double friction, bool reuse);
  void AssembleBlock();
  void MomentumStep(double friction, bool restart, double* theta);
  void SolveContacts(double h, double friction);
  void UpdateInertia(int i);
  void Project();
  bool SplitOrMerge();
  double NominalLength(int from_b) const;  // Rest length of the element from_b-th from end B.
  double ComputeGaps();
  double ComputeStableStep() const;

  ExactChainParams params_;
  // Elements, end A first.
  std::vector<Eigen::Vector3d> c_, v_, w_;
  std::vector<Eigen::Quaterniond> q_;
  std::vector<double> l_, m_, inertia_t_, inertia_a_;
  // Joint forces of the last solve [N], N + 1 entries.
  std::vector<Eigen::Vector3d> force_;
  // End anchors during a Step.
  struct EndState {
    Eigen::Vector3d p, v, a;
    Eigen::Matrix3d mobility;
  };
  EndState end_a_{}, end_b_{};
  // The banded system of 2N + 1 block rows and its factor, rows k and 2N - k side by side
  // (layout in exact_chain.cpp), its right-hand side and solution.
  std::vector<double> band_;
  // Factor from row N + 1 to row N + 2 (row-major), then the blocks (N + 2, N) and (N + 3, N + 1).
  std::array<double, 11> middle_{};
  std::vector<Eigen::Vector3d> rhs_, sol_, free_v_;
  std::vector<double> minv_;
  // Joint gaps and element axes of the current positions (valid while gaps_current_).
  std::vector<Eigen::Vector3d> gap_, a_axis_;
  double gap_max_ = 0.0;  // Largest gap component [m].
  bool gaps_current_ = false;
  // Workspace of the projection (N + 1 blocks).
  std::vector<Eigen::Matrix3d> proj_dinv_, proj_lower_;
  std::vector<Eigen::Vector3d> proj_sol_;
  // Contacts of the current Step, their gaps left, their impulses, the impulses of the next
  // and of the last iteration and the forces the next solve starts from; those of the last Step.
  std::vector<ChainContact> contacts_, last_contacts_;
  std::vector<double> contact_gap_;
  std::vector<Eigen::Vector3d> contact_impulse_, contact_next_, contact_previous_;
  std::vector<Eigen::Vector3d> contact_force_, last_contact_force_;
  int live_contacts_ = 0;
  std::vector<Eigen::Vector3d> rhs_base_, element_impulse_;
  std::vector<int> contacts_per_element_;
  std::vector<Eigen::Vector3d> contact_arm_;
  std::vector<double> contact_mobility_, contact_target_;
  // Whether every contact solve of the current Step, of the last one, came near its tolerance:
  // voxel contacts start from the last Step's forces only then (an infeasible set, such as a chain
  // squeezed between opposite faces, would otherwise carry growing impulses on).
  bool contacts_settled_ = true;
  bool last_contacts_settled_ = false;
  // The mobility of a few elements (column-major, six rows and columns per element: velocity
  // and angular velocity for impulse and angular impulse), those elements counted from end B,
  // and the sub-step and chain size it was built for; the contacts of the present block step,
  // each one's element in block_from_b_ and their normals.
  std::vector<double> block_mobility_;
  std::vector<int> block_from_b_;
  std::vector<int> block_now_, block_index_;
  std::vector<Eigen::Vector3d> block_normals_;
  // The present block's Delassus matrix (column-major, three rows and columns per contact) and
  // the contacts it was assembled for.
  std::vector<double> block_w_;
  std::vector<int> block_w_contacts_;
  // The contacts of the last block step and the state (CoulombState) each was found in.
  std::vector<ChainContact> block_last_;
  std::vector<signed char> block_last_state_;
  double block_h_ = 0.0;
  int block_elements_ = 0;
  int active_contacts_ = 0;
  int contact_solves_ = 0;    // Re-solves of the current Step.
  double stable_step_ = 0.0;  // StableStep of the present state [s].
};

}  // namespace marsupial::sim
