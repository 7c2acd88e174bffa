#pragma once
// Sectional (2-D) hydrodynamics of a symmetric section in deep water: the section's
// geometry, the Frank close-fit source method, and the result types every section solver
// returns (the Lewis/Ursell-Tasai multipole method in lewis.hpp returns the same types).
//
// Frame and conventions (common/conventions.hpp): y to port, z up from the calm waterline,
// time dependence e^{+i omega t}. A section is given by its half contour on y >= 0, from the
// keel on the centreline to the waterline. The solvers work per unit length of a cylinder
// with that section, for the three modes of a symmetric section:
//   sway (index 0, DOF 2), heave (1, DOF 3), roll (2, DOF 4),
// roll being a rotation about the x axis through (y = 0, z = roll_axis_z), positive lifting
// port (y > 0). Motion xi_k(t) = Re{xi_k e^{i omega t}}; the hydrodynamic force of mode k on
// the section is  F_j = -(-omega^2 a_jk + i omega b_jk) xi_k  (Newman 1977, ch. 6).
//
// Units per metre of length: a22, a33 in kg/m; a24 in kg (kg m/m); a44 in kg m (kg m^2/m);
// b likewise per second. Exciting forces per unit wave amplitude: N/m/m (sway, heave),
// N m/m/m (roll).
//
// Frank (1967), "Oscillation of cylinders in or below the free surface of deep fluids",
// NSRDC report 2375: straight segments on the contour, the deep-water Green function
// (here in e^{+i omega t} form, nu = omega^2/g, Im u <= 0)
//   G = ln r1 - ln r2 - 2 Re[e^u (E1(u) - i pi)] + i 2 pi Re[e^u],
//   u = nu (z + zeta) - i nu |y - eta|,  r1, r2 the distances to the source and its image,
// integrated over each segment in closed form with exp_e1 (common/special_functions.hpp).
// The unknowns are either Frank's source strengths or, by default, the potential itself
// (Green's identity, more accurate with straight segments). Irregular frequencies are
// removed with extra conditions on the interior waterline; see docs/frank.md for the
// derivation and the measured accuracy.
#include <filesystem>
#include <string>
#include <vector>

#include "seakeep/common/environment.hpp"
#include "seakeep/common/types.hpp"
#include "seakeep/offsets/hull.hpp"

namespace seakeep::strip {

/// Mode indices of the 3-vectors and 3x3 matrices of a symmetric section.
inline constexpr int kSway = 0, kHeave = 1, kRoll = 2;

// ------------------------------------------------------------------------------------------
// Geometry
// ------------------------------------------------------------------------------------------

enum class SectionKind {
  surface_piercing,  ///< keel on the centreline -> waterline z = 0 at y = B/2 > 0
  submerged,         ///< keel on the centreline -> back to the centreline below z = 0 (bulb slice)
  degenerate,        ///< no area (zero-width Wigley end, station above water): coefficients 0
};

/// A symmetric section: its half contour (y >= 0) keel first, validated. Build it with
/// make_section, section_from_station or read_section_csv (they check the contour).
struct Section {
  std::string name;              ///< "sections/box.csv" or "station x = 12.5 m": named in messages
  std::vector<Vector2d> points;  ///< (y, z) in m, ship frame; keel first
  SectionKind kind = SectionKind::degenerate;
  std::vector<std::string> notes;  ///< what was changed on reading (snapped, merged points)
};

struct SectionProperties {
  double beam = 0.0;        ///< B = 2 y at the waterline, m (0 for submerged/degenerate)
  double draft = 0.0;       ///< T = -z of the keel, m
  double area = 0.0;        ///< A, immersed area of the whole section (both sides), m^2
  double girth = 0.0;       ///< length of the half contour, m
  double centroid_z = 0.0;  ///< z of the centre of A (centre of buoyancy), m
  double max_beam = 0.0;    ///< 2 max(y), m (= beam for wall-sided sections)
  double top_z = 0.0;       ///< highest point: 0 when surface piercing, < 0 when submerged
  /// Beam for the nondimensional forms: B when surface piercing, max_beam when submerged.
  double reference_beam() const { return beam > 0.0 ? beam : max_beam; }
};

/// Checks and normalises a half contour given by a user (a section file, code): at least 2
/// finite points, y >= 0, the first point on the centreline (the keel, lowest point), no
/// point below it, z <= 0, the last point on the waterline z = 0 (snapped within 1e-6 of the
/// size) or, for a submerged section, back on the centreline; no other point on the
/// centreline, no self-crossing, positive draft and area. Consecutive duplicates are
/// merged. Throws InputError naming `name`, the point (1-based) and the value; `lines`
/// (optional, one per point) puts file lines into the messages.
Section make_section(std::vector<Vector2d> points, std::string name, const std::vector<int>& lines = {});

/// The wetted part of a hull station (offsets::wetted_part), for strip theory. Unlike
/// make_section it accepts degenerate stations - above water, zero width (Wigley ends), zero
/// draft - and returns them with kind degenerate (every coefficient is then 0 and the solver's
/// Summary says why). A run of points on the centreline at the keel (a zero-thickness fin)
/// is dropped with a note. Geometric errors (a crossing contour) still throw InputError.
Section section_from_station(const offsets::Station& station, const std::string& name = "");

/// Reads a section file: CSV with columns y_m,z_m (a header line is optional, '#' comments),
/// the half contour keel first as for make_section. Errors name the file and line.
Section read_section_csv(const std::filesystem::path& file);
/// Writes a section file readable by read_section_csv (with `comment` lines first).
void write_section_csv(const std::filesystem::path& file, const Section& section,
                       const std::vector<std::string>& comment = {});

SectionProperties section_properties(const Section& section);

/// How segment ends are placed along each smooth piece of the contour.
enum class Spacing {
  uniform,  ///< equal girth steps
  cosine,   ///< cosine clustering toward corners and the waterline (not a smooth keel)
};

/// The contour cut into straight segments (the close fit): nodes on the input polygon,
/// every corner (turning by more than `corner_angle_deg`) kept as a node.
struct Segments {
  std::vector<Vector2d> nodes;      ///< N + 1 points (y, z), keel first, m
  std::vector<Vector2d> midpoints;  ///< N collocation points, m
  std::vector<double> lengths;      ///< N segment lengths, m
  std::vector<Vector2d> normals;    ///< N unit normals into the fluid (out of the body)
  std::vector<int> corners;         ///< node indices kept as corners (the keel or top if sharp)
  int size() const { return static_cast<int>(lengths.size()); }
};

/// Cuts `section` into `segments` straight segments. Corners become nodes and the segments
/// are shared among the smooth pieces between them in proportion to girth (at least one
/// each). Throws InputError if the section has more pieces than `segments`, or is degenerate.
Segments discretize(const Section& section, int segments, Spacing spacing = Spacing::cosine,
                    double corner_angle_deg = 25.0);

// ------------------------------------------------------------------------------------------
// Results (shared by the Frank and Lewis solvers)
// ------------------------------------------------------------------------------------------

/// Sectional coefficients at one frequency, per unit length, roll about the result's axis.
struct SectionHydrodynamics {
  double omega = 0.0;        ///< rad/s
  double wave_number = 0.0;  ///< nu = omega^2 / g, rad/m
  /// a_jk (j, k = sway, heave, roll): symmetric; the heave row/column is uncoupled (zero).
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();
  /// b_jk from the pressure on the body (near field); b_jj >= 0.
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();
  /// The same from the radiated waves (far field): b_jk = rho g^2 Re(A_j^+ conj A_k^+ +
  /// A_j^- conj A_k^-) / (2 omega^3) (mean energy flux of the radiated waves, deep water).
  Eigen::Matrix3d damping_far_field = Eigen::Matrix3d::Zero();
  /// A_k^+: complex amplitude of the radiated wave at y -> +inf per unit motion amplitude,
  /// zeta = Re{A e^{i(omega t - nu y)}}. At y -> -inf the amplitude is -A^+ (sway, roll)
  /// and +A^+ (heave).
  Eigen::Vector3cd wave_amplitude = Eigen::Vector3cd::Zero();
  /// Beam waves travelling toward +y (beta = 90 deg), per unit wave amplitude, phase
  /// relative to the elevation at y = 0: Froude-Krylov part, diffraction part and their sum
  /// computed directly from the pressure on the fixed section. For waves toward -y the sway
  /// and roll values change sign.
  Eigen::Vector3cd froude_krylov = Eigen::Vector3cd::Zero();
  Eigen::Vector3cd diffraction = Eigen::Vector3cd::Zero();
  Eigen::Vector3cd exciting = Eigen::Vector3cd::Zero();
  /// The exciting force from the radiation solution alone (Haskind relation in 2-D; Newman
  /// 1962, J. Ship Res. 6(3)): F_k = -2 pi rho g M_k^-, M_k^- the far-field source strength
  /// of psi_k toward the incoming waves (docs/frank.md). A check on `exciting`.
  Eigen::Vector3cd haskind = Eigen::Vector3cd::Zero();
  /// Condition estimate of the linear systems solved, the worse of the symmetric and
  /// antisymmetric ones: 1/rcond (1-norm) of a square LU, or the ratio of the largest to the
  /// smallest Cholesky pivot of the least-squares normal equations (1 when degenerate).
  double condition = 1.0;
};

/// The 2-D radiation potentials on the contour (what strip theory's diffraction integrals
/// need: the sectional diffraction "forces" h_j of Salvesen, Tuck & Faltinsen 1970, eqs. 21
/// and 60, summed into the exciting forces in eqs. 18-19 and 56-58; STF's psi_j is per unit
/// displacement, i omega times this one). psi_k is the potential for unit
/// velocity amplitude of mode k: phi_k = i omega xi_k psi_k, d psi_k / dn = n_k on the body.
/// Values at the segment midpoints of the result's Segments (where the potential is quadratic
/// on a segment: its mean over the segment, so that sum psi n_j L gives the sway and heave
/// forces exactly; roll's n_4 varies along a segment and needs the slope too) (right half; on
/// the mirrored half psi(-y) = -psi(y) for sway and roll, +psi(y) for heave).
struct SectionPotentials {
  double omega = 0.0;
  Eigen::MatrixX3cd radiation;  ///< N x 3 (sway, heave, roll), m^2/s per m/s (m^2/s per rad/s for roll)
  /// d psi_k / ds on each segment, s the girth from the keel (N x 3; zero where the potential
  /// is constant on the segment). With it, int psi_k f ds = sum (psi_k f(mid) L + slope f' L^3/12)
  /// is exact for f linear along a segment (roll's n_4).
  Eigen::MatrixX3cd radiation_slope;
  /// Diffraction potential of beam waves toward +y per unit wave amplitude at the right-half
  /// midpoints and at their mirror images (N x 2: column 0 at (y, z), column 1 at (-y, z));
  /// zero when FrankOptions::diffraction is false.
  Eigen::MatrixX2cd diffraction;
};

/// What the solver did and whether to trust it (STYLE.md: a Summary with every result).
struct SolverSummary {
  enum class Status { ok, warning, degenerate, failed };
  Status status = Status::ok;
  std::string method;                 ///< e.g. "close-fit (Frank 1967), potential (Green's identity) on 32 segments ..."
  std::string irregular_frequencies;  ///< the treatment used
  double worst_condition = 1.0;       ///< largest condition estimate over the frequencies
  std::vector<std::string> notes;     ///< what to know (degenerate section, snapped points)
  std::vector<std::string> warnings;  ///< results to distrust, with the threshold and reason
  bool usable() const { return status != Status::failed; }
  /// One paragraph: method, treatment, condition and every note and warning.
  std::string message() const;
};

struct SectionResult {
  Section section;
  SectionProperties properties;
  Segments segments;                          ///< empty for a degenerate section
  double roll_axis_z = 0.0;                   ///< roll reference (0, roll_axis_z), m
  std::vector<SectionHydrodynamics> frequencies;  ///< in the order asked
  std::vector<SectionPotentials> potentials;      ///< one per frequency if asked for
  SolverSummary summary;
};

/// Moves the roll reference of a result from z = `from_z` to z = `to_z` on the centreline by
/// the rigid-body transform n_4' = n_4 + (to_z - from_z) n_2:
///   a24' = a24 + d a22,  a44' = a44 + 2 d a24 + d^2 a22  (d = to_z - from_z; same for b),
///   F_4' = F_4 + d F_2, A_4' = A_4 + d A_2.
SectionHydrodynamics move_roll_axis(const SectionHydrodynamics& h, double from_z, double to_z);

// ------------------------------------------------------------------------------------------
// Frank close-fit method
// ------------------------------------------------------------------------------------------

/// What the unknowns on the segments are. Both use Frank's Green function and closed-form
/// segment integrals; they differ in accuracy (docs/frank.md: measured on a semicircle,
/// heave added mass at 32 segments, potential 0.02 %, source 1.3 %; the source form
/// converges like 1/N with flat segments, the potential form like 1/N^2 or faster).
enum class Formulation {
  potential,  ///< Green's identity, unknown potential per segment (the "direct" method; default)
  source,     ///< Frank (1967): unknown source strength per segment
};

/// How the potential varies along each segment in the potential formulation (the unknowns
/// are always the values at the segment midpoints, where the equations are collocated).
enum class PotentialShape {
  /// Constant on each segment: the classical low-order panel method. Error ~1/N^2, with a
  /// large constant for roll of a box: b44 changes 0.7-0.85 % from 32 to 64 segments.
  constant,
  /// Quadratic on each segment through the midpoint values of it and its neighbours on the
  /// same smooth piece (the mirror image at the keel), every radiation integral exact for it,
  /// roll's n_4 linear along a segment. On straight-sided sections (box, V) every
  /// coefficient changes < 0.06 % from 32 to 64 segments (b44 of the box 0.02 %, error
  /// ~1/N^2.6); on curved sections it gains nothing (the flat segments' geometry error
  /// dominates) and is 0.1-0.2 % further from Ursell/the multipoles at omega^2 R/g = 3 with 32
  /// segments (docs/frank.md). The beam-sea diffraction problem is solved for the total
  /// potential (dphi/dn = 0 on the body, the incident potential on the right-hand side), so
  /// the direct exciting force converges like the radiation forces. The potentials handed
  /// out are segment means, with their slopes (SectionPotentials).
  quadratic,
  /// `quadratic` when a piece of the contour (between corners) is straight, `constant` when
  /// every piece is curved (default): a box, a V or a hard-chine section is computed as
  /// `quadratic`, a circle, a Lewis form or a round-bilge station exactly as `constant`
  /// (where the constant shape's error partly cancels the flat segments' geometry error).
  automatic,
};

enum class IrregularFrequencyFix {
  none,                ///< the original equations: wrong near the interior eigenfrequencies
  interior_waterline,  ///< extra conditions on the interior waterline z = 0, |y| < B/2 (default)
};

struct FrankOptions {
  int segments = 32;              ///< N straight segments on the half contour (4..2000)
  Formulation formulation = Formulation::potential;
  PotentialShape shape = PotentialShape::automatic;  ///< potential formulation only
  Spacing spacing = Spacing::cosine;
  double corner_angle_deg = 25.0; ///< contour turning above this is a corner (kept as a node)
  /// potential: Green's identity = 0 at points of the interior waterline, all equations
  /// solved together by least squares (normal equations). source: source segments on the
  /// interior waterline whose strengths give zero vertical velocity under it (square system).
  IrregularFrequencyFix irregular_fix = IrregularFrequencyFix::interior_waterline;
  int waterline_points = 0;       ///< points (potential) or segments (source) on the interior half waterline; 0: automatic
  double roll_axis_z = 0.0;       ///< z of the roll axis on the centreline, m (0: waterline)
  /// Solve the beam-sea diffraction problem too; without it `exciting` comes from the Haskind
  /// relation and `diffraction` = Haskind - Froude-Krylov.
  bool diffraction = true;
  bool potentials = false;        ///< keep the potentials on the contour (SectionPotentials)
  /// Throws InputError naming the field and its allowed range.
  void validate() const;
};

/// Frank's method for one section, frequency-independent work done once: segments, the
/// Rankine parts of the influence matrices. solve() is then cheap per frequency.
class FrankSolver {
 public:
  /// Validates `options`, discretizes the section (InputError when that fails).
  FrankSolver(Section section, const FrankOptions& options = {});

  const Section& section() const { return section_; }
  const SectionProperties& properties() const { return properties_; }
  const Segments& segments() const { return segments_; }
  const FrankOptions& options() const { return options_; }
  /// Points (potential) or segments (source) on the interior half waterline; 0 without.
  int waterline_points() const { return lid_count_; }
  /// Whether the potential is quadratic on the segments (PotentialShape::quadratic, or
  /// automatic on a contour with a straight piece).
  bool quadratic_shape() const { return quadratic_; }

  /// One frequency (omega > 0, rad/s). `potentials` (optional) receives the potentials.
  /// Throws InputError for omega <= 0 or a non-deep `env` (finite depth is not implemented),
  /// NumericalError if a system is singular or a result is not finite.
  SectionHydrodynamics solve(double omega, const Environment& env,
                             SectionPotentials* potentials = nullptr) const;
  /// Every frequency, with the Summary (conditioning, resolution warnings).
  SectionResult solve(const std::vector<double>& omegas, const Environment& env) const;
  /// The limit omega -> inf (phi = 0 on the free surface, G = ln r1 - ln r2): added mass only
  /// (damping and waves vanish), omega and wave_number set to +inf. Potential formulation.
  SectionHydrodynamics infinite_frequency(const Environment& env = {}) const;

  struct Workspace;  // per-frequency arrays, reused across the frequencies of one solve (frank.cpp)

  /// y of the interior waterline points (potential: collocation points; source: segment
  /// ends from the centreline to the waterline); empty without the irregular-frequency fix.
  const std::vector<double>& waterline_nodes() const { return lid_nodes_; }

 private:
  SectionHydrodynamics solve(double omega, const Environment& env, SectionPotentials* potentials,
                             Workspace& work) const;

  Section section_;
  SectionProperties properties_;
  FrankOptions options_;
  Segments segments_;
  int lid_count_ = 0;
  std::vector<double> lid_nodes_;
  bool quadratic_ = false;  // the quadratic shape (PotentialShape quadratic, or automatic with a straight piece)
  // Frequency-independent Rankine parts (ln r1 - ln r2) of the influence coefficients of
  // each body segment and its mirror image, for the symmetric [0] and antisymmetric [1]
  // problems, at every collocation point (body midpoints, then waterline points):
  // single layer (potential of unit source strength), double layer (potential of unit
  // potential jump; potential formulation) and normal velocity at the body points (source).
  Eigen::MatrixXd rankine_single_[2], rankine_double_[2], rankine_normal_[2];
  // Collocation points w_p (body midpoints, then waterline points) and segment end points
  // c_k (body nodes, then lid nodes for the source formulation), as y + i z.
  std::vector<cdouble> field_, nodes_;
  // ln(-U) of U = -i (w_p - conj c_k) and U = -i (w_p + c_k) (mirror node), p-major: the
  // wave-term arguments are u = nu U, so ln(-u) = ln(nu) + ln(-U) costs no log per frequency.
  std::vector<cdouble> log_direct_, log_mirror_;
  // Per image (0 the node, 1 its mirror): the pairs sorted by |U| and -U in that order, split
  // into real and imaginary parts: the power-series points of a frequency are a prefix.
  std::vector<int> pair_order_[2];
  std::vector<double> pair_abs_[2], pair_xr_[2], pair_xi_[2];
  // PotentialShape::quadratic: on segment j, phi(t) = phi_j + a_j t + b_j t^2 (t the girth from
  // its midpoint), a_j = sum first[m] phi[index[m]], b_j = sum second[m] phi[index[m]], for
  // the symmetric [0] and antisymmetric [1] problems (the mirror image enters at the keel).
  struct Stencil {
    int index[3] = {0, 0, 0};
    double first[3] = {0.0, 0.0, 0.0}, second[3] = {0.0, 0.0, 0.0};
  };
  std::vector<Stencil> stencils_[2];
  // Roll's normal velocity n_4 varies linearly along a segment, at roll_rate_ per metre: the
  // Rankine part of int G (t roll_rate_) ds at every collocation point (antisymmetric).
  Eigen::VectorXd roll_rate_, rankine_roll_rate_;
  // Per problem, 3 x N: int n_j phi ds over the whole contour = force_weights_.row(j) * phi
  // (the midpoint rule for constant phi; with the quadratic shape, exact for it).
  Eigen::MatrixXd force_weights_[2];
};

/// Convenience: FrankSolver(section, options).solve(omegas, env).
SectionResult solve_frank(const Section& section, const std::vector<double>& omegas,
                          const FrankOptions& options = {}, const Environment& env = {});

}  // namespace seakeep::strip
