// Catenary: the solved shape of a hanging tether, its regime and its tensions.
#pragma once

#include <array>

#include <Eigen/Core>

namespace marsupial::catenary {

/// Below this horizontal span, relative to the length, a tether is treated as vertical.
inline constexpr double kVerticalSpanRatio = 1e-9;

/// The regime of a solved tether.
enum class CatenaryStatus {
  kSlack,          ///< One catenary arc (including nearly taut tethers).
  kTaut,           ///< Length <= straight distance: the straight segment O-A.
  kVertical,       ///< Ends on one vertical line: two vertical strands meeting at the bottom.
  kTouchesGround,  ///< Part of the tether lies on the ground.
};

/// "slack", "taut", "vertical" or "touches_ground".
const char* ToString(CatenaryStatus status);

/// Whether a piece of the curve is a catenary arc or a straight segment.
enum class CurvePieceKind { kArc, kSegment };

/// One piece of the curve in the vertical plane through O: coordinates (x, z) with x along
/// Catenary::e_WH and z up, both measured from O [m].
struct CurvePiece {
  CurvePieceKind kind = CurvePieceKind::kSegment;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< (x, z) at the start of the piece [m].
  Eigen::Vector2d end = Eigen::Vector2d::Zero();    ///< (x, z) at the end of the piece [m].
  double length = 0.0;                              ///< Arclength of the piece [m].
  /// Tension law T = w * sqrt(a^2 + sigma^2) with sigma = sigma_start + sigma_rate * s, s the
  /// arclength from the piece start. On arcs a is the catenary parameter and sigma the signed
  /// arclength from the vertex; a = +inf means an undetermined (infinite) tension.
  double a = 0.0;
  double sigma_start = 0.0;  ///< [m].
  double sigma_rate = 0.0;   ///< 1 on arcs and hanging strands, 0 on lying parts.
  double u_start = 0.0;      ///< Arcs: asinh(sigma_start / a), the slope angle parameter at start.
  double delta_u = 0.0;      ///< Arcs: increase of that parameter over the piece.
};

/// A solved tether between O and A (world frame W, z up). All lengths [m], tensions [N].
struct Catenary {
  CatenaryStatus status = CatenaryStatus::kSlack;
  /// Catenary parameter H / w [m]: +inf when taut (and not vertical), 0 when vertical or when
  /// a lying part carries no tension.
  double a = 0.0;
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();  ///< Winch outlet O.
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< UAV attachment A.
  /// Unit horizontal axis x of the tether's vertical plane, from O toward A (world x when the
  /// ends are on one vertical line); the plane's z axis is world z, its origin O.
  Eigen::Vector3d e_WH = Eigen::Vector3d::UnitX();
  double span = 0.0;    ///< Horizontal distance h between O and A.
  double rise = 0.0;    ///< Height of A above O, v = z_A - z_O.
  double length = 0.0;  ///< Length of the curve: the tether length; the distance if taut.
  double weight_per_length = 0.0;                          ///< w [N/m].
  Eigen::Vector3d lowest_point = Eigen::Vector3d::Zero();  ///< Middle of the lying part if any.
  /// Largest vertical distance between the chord O-A and the curve; for exactly vertical ends
  /// (span 0) the height of the upper end above the lowest point, which the nearly vertical sag
  /// approaches (logarithmically slowly) as the span goes to 0.
  double sag = 0.0;
  double horizontal_tension = 0.0;     ///< H = w * a; +inf when taut.
  double tension_O = 0.0;              ///< Tension at O, w * sqrt(a^2 + sigma_O^2); +inf when taut.
  double tension_A = 0.0;              ///< Tension at A; +inf when taut.
  double lying_length = 0.0;           ///< Length lying on the ground.
  std::array<CurvePiece, 4> pieces{};  ///< The curve from O to A, pieces[0..piece_count).
  int piece_count = 0;
};

}  // namespace marsupial::catenary
