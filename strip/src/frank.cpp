// The close-fit method of Frank (1967, NSRDC report 2375) in e^{+i omega t} form: straight
// segments on the contour, the deep-water Green function integrated over each segment in
// closed form, and two choices of unknowns (FrankOptions::formulation).
//
// Green function. Complex position w = y + i z, source point c = eta + i zeta. With
// u = -i nu (w - conj c) (Re u <= 0) the Green function (ln r near the source) is
//   G = Re Omega + i 2 pi Re e^u,  Omega = ln(w - c) - ln(w - conj c) - 2 H(u),
//   H(u) = e^u (E1(u) + i pi) for Im u > 0,  e^u (E1(u) - i pi) for Im u < 0,
// one analytic function in the left half-plane (H = -e^u Ei(-u)). G_z = nu G on z = 0 and
// G ~ 2 pi i e^{nu (z + zeta) - i nu |y - eta|} far away (outgoing for e^{+i omega t}).
//
// Segment integrals, c = c1 + s e over [0, L] (e = e^{i alpha}; dH/du = H - 1/u):
//   int ln|w - c| ds       = Re -[V ln V - V]_{V1}^{V2},  V = (w - c) conj(e)
//   int H(u) ds            = -i e / nu [H(u) + ln(-u)]
//   int e^u ds             = -i e / nu [e^u]
//   d/dw int ln(w - c) ds  = -conj(e) ln(v2 / v1),  v = w - c     (source: field velocity)
//   d/dw int H ds          = -e [H]
//   int d/dn_c ln|c - w| ds = arg(V2 / V1),  V = c - w, n right of e   (potential: double layer)
//   int d/dn_c H ds        = i [H]                       (n right of e; -i for n left of e)
// The brackets are differences between the end points; image terms use conj(w).
//
// Potential formulation (Green's identity over the fluid, n into the fluid):
//   pi phi(x) + int phi dG/dn_c ds = int G dphi/dn ds   on the body,
//   int phi dG/dn_c ds - int G dphi/dn ds = 0            at points inside the body.
// Irregular frequencies: the second form at points of the interior waterline (z = 0,
// |y| < B/2), solved with the body equations by least squares (normal equations, Cholesky).
// The physical solution satisfies these rows exactly; the spurious interior modes do not.
//
// Source formulation (Frank): phi = int sigma G ds, body rows pi sigma_i + int sigma dG/dn.
// Irregular frequencies: sources also on the interior waterline with, under them, zero
// vertical velocity of the interior flow: phi_z = -2 pi sigma_L + nu phi there, so the rows
// read nu phi - 2 pi sigma_L = 0. The interior problem is then uniquely solvable.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "seakeep/common/errors.hpp"
#include "seakeep/common/special_functions.hpp"
#include "section_internal.hpp"
#include "seakeep/strip/section.hpp"

namespace seakeep::strip {
namespace {

constexpr double kPi = std::numbers::pi;
const cdouble kI(0.0, 1.0);

// The hot loops are also compiled for AVX2 and chosen at load time (GCC function clones);
// other builds use the portable version.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__) && defined(__linux__)
#define SEAKEEP_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SEAKEEP_VECTOR_CLONES
#endif

cdouble to_complex(const Vector2d& p) { return {p.x(), p.y()}; }

constexpr double kEulerGamma = 0.57721566490153286060651209008240243;

// H(u) = e^u (E1(u) +/- i pi), the sign of Im u (the side of the cut) choosing.
cdouble wave_h(cdouble u, cdouble exp_u) {
  const cdouble f = exp_e1(u);
  return std::signbit(u.imag()) ? f - kI * kPi * exp_u : f + kI * kPi * exp_u;
}

// The wave-term arguments u = nu U of one frequency, evaluated together. For |u| <= 6 the
// power series H = -e^u (gamma + ln(-u) + sum_{n>=1} (-u)^n / (n n!)) (A&S 5.1.10 with
// Ei(-u) = -E1(u) +/- i pi) is summed for all points at once, with split real/imaginary
// arrays the compiler vectorises; its terms stay below e^{|u|} while H ~ 1/|u|, so it
// keeps 13 digits. Larger |u| go through exp_e1. ln(-u) = ln(nu) + ln(-U) is precomputed.
constexpr double kSeriesRadius = 6.0;

// Terms n = 2..terms of sum x^n/(n n!) added to (c, d), given the n = 1 term in (a, b) = x.
// Plain restrict pointers: the loop over points vectorises.
SEAKEEP_VECTOR_CLONES
void series_terms(std::size_t m, int terms, const double* __restrict x, const double* __restrict y,
                  double* __restrict a, double* __restrict b, double* __restrict c, double* __restrict d) {
  for (int n = 2; n <= terms; ++n) {
    const double inv_n = 1.0 / n;
    for (std::size_t i = 0; i < m; ++i) {
      const double re = (a[i] * x[i] - b[i] * y[i]) * inv_n;
      const double im = (a[i] * y[i] + b[i] * x[i]) * inv_n;
      a[i] = re;
      b[i] = im;
      c[i] += re * inv_n;
      d[i] += im * inv_n;
    }
  }
}

// Terms of sum x^n/(n n!) needed for |x| <= r: the first n with r^n/(n n!) < 1e-17.
int series_term_count(double r) {
  int terms = 1;
  double t = r;  // r^n / n! for n = terms
  while (t / terms > 1e-17 && terms < 200) {
    ++terms;
    t *= r / terms;
  }
  return terms;
}

struct SeriesBatch {
  std::vector<int> index;
  std::vector<double> xr, xi, tr, ti, sr, si;
  double r_max = 0.0;
  void clear() {
    index.clear(), xr.clear(), xi.clear();
    r_max = 0.0;
  }
  void add(int i, cdouble x, double r) {
    index.push_back(i), xr.push_back(x.real()), xi.push_back(x.imag());
    r_max = std::max(r_max, r);
  }
  // sum_{n>=1} x^n / (n n!) for every x, the same number of terms for all.
  void sum() {
    const std::size_t m = xr.size();
    tr = xr, ti = xi, sr = xr, si = xi;
    series_terms(m, series_term_count(r_max), xr.data(), xi.data(), tr.data(), ti.data(), sr.data(), si.data());
  }
};

}  // namespace

struct FrankSolver::Workspace {
  std::vector<cdouble> Hd, Kd, Ed, Hm, Km, Em;  // wave terms per (field point, node)
  std::vector<cdouble> ew, ecd, ecm;            // separable factors of e^u
  SeriesBatch batch[6];                         // power-series points by |u|
  Eigen::MatrixXd single_re[2], layer_re[2];
  std::vector<cdouble> Ld, Lm;         // Lambda = K + u (ln(-u) - 1), d Lambda/du = K (quadratic shape)
  Eigen::MatrixXd wave1[2], wave2[2];  // first and second moments of the wave double layer
  // The least-squares solve's matrices, kept from one frequency to the next: above ~100
  // segments each is over glibc's mmap threshold, and allocating them per frequency cost
  // page faults that were 58 % of a 128-segment run (bench_frank, this VM).
  Eigen::MatrixXd Ar, Rp, B, X;
  std::vector<double> cholesky;
};

namespace {

// (e^x - 1) / x without cancellation.
cdouble phi1(cdouble x) {
  if (std::abs(x) < 1e-3) return 1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x / 120.0)));
  return (std::exp(x) - 1.0) / x;
}

// Solves R X = B for symmetric positive definite R (lower triangle read), real, by Cholesky
// on a row-major copy (inner loops vectorise). Returns the pivot ratio (inf if not definite).
SEAKEEP_VECTOR_CLONES
double real_cholesky_solve(const Eigen::MatrixXd& R, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                           std::vector<double>& l) {
  const int n = static_cast<int>(R.rows()), r = static_cast<int>(B.cols());
  l.assign(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) l[i * n + j] = R(i, j);
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (int j = 0; j < n; ++j) {
    const double* lj = &l[j * n];
    double d = l[j * n + j];
    for (int k = 0; k < j; ++k) d -= lj[k] * lj[k];
    if (!(d > 0.0)) return std::numeric_limits<double>::infinity();
    const double ljj = std::sqrt(d);
    l[j * n + j] = ljj;
    lo = std::min(lo, ljj), hi = std::max(hi, ljj);
    for (int i = j + 1; i < n; ++i) {
      double* li = &l[i * n];
      double v = li[j];
      for (int k = 0; k < j; ++k) v -= li[k] * lj[k];
      li[j] = v / ljj;
    }
  }
  X.resize(n, r);
  std::vector<double> y(n), x(n);
  for (int c = 0; c < r; ++c) {
    for (int i = 0; i < n; ++i) {
      const double* li = &l[i * n];
      double v = B(i, c);
      for (int k = 0; k < i; ++k) v -= li[k] * y[k];
      y[i] = v / li[i];
    }
    for (int i = n - 1; i >= 0; --i) {
      double v = y[i];
      for (int k = i + 1; k < n; ++k) v -= l[k * n + i] * x[k];
      x[i] = v / l[i * n + i];
    }
    for (int i = 0; i < n; ++i) X(i, c) = x[i];
  }
  return hi / lo;
}

cdouble v_log_v(cdouble v) { return v * std::log(v) - v; }

// int_{-h}^{h} t^m e^{a t} dt for m = 0, 1, 2: closed form, or the power series for |a h| <= 2
// (no cancellation in long waves).
std::array<cdouble, 3> exp_moments(cdouble a, double h) {
  const cdouble x = a * h;
  if (std::abs(x) > 2.0) {
    const cdouble ep = std::exp(x), em = std::exp(-x);
    const cdouble m0 = (ep - em) / a;
    const cdouble m1 = (h * (ep + em) - m0) / a;
    const cdouble m2 = (h * h * (ep - em) - 2.0 * m1) / a;
    return {m0, m1, m2};
  }
  // a^k/k! int t^{m+k} dt = x^k/k! 2 h^{m+1}/(m+k+1) for m + k even.
  cdouble m[3] = {0.0, 0.0, 0.0};
  cdouble term = 1.0;
  for (int k = 0; k < 60; ++k) {
    if (k > 0) term *= x / static_cast<double>(k);
    for (int j = 0; j < 3; ++j)
      if ((k + j) % 2 == 0) m[j] += term * (2.0 / (k + j + 1));
    if (k > 3 && std::abs(term) < 1e-18) break;
  }
  return {m[0] * h, m[1] * (h * h), m[2] * (h * h * h)};
}

// Re int_{-h}^{h} t ln|c(t) - w| dt over the segment c(t) = mid + t e: with d = (mid - w) conj(e)
// and the antiderivative (t^2 - d^2)/2 ln(t + d) - t^2/4 + d t/2 (principal log, continuous
// along the line t + d),  Re[(h^2 - d^2)/2 (ln(h + d) - ln(-h + d)) + d h].
double log_single_moment(cdouble w, cdouble mid, cdouble e, double h) {
  const cdouble d = (mid - w) * std::conj(e);
  return (0.5 * (h * h - d * d) * (std::log(h + d) - std::log(-h + d)) + d * h).real();
}

// int_{-h}^{h} t^m d/dn ln|c(t) - w| dt (m = 0, 1, 2) over the same segment, n = -i e (right of
// e): the kernel is Im 1/(t + d), and
//   I0 = ln((h + d)/(-h + d)),  I1 = 2h - d I0,  I2 = -2 d h + d^2 I0  (moments of 1/(t + d)),
// the logs principal (t + d runs along a horizontal line that misses the cut unless w is on
// the segment: `self`, where the kernel of a flat segment is zero).
std::array<double, 3> log_double_moments(cdouble w, cdouble mid, cdouble e, double h, bool self) {
  if (self) return {0.0, 0.0, 0.0};
  const cdouble d = (mid - w) * std::conj(e);
  const cdouble I0 = std::log(h + d) - std::log(-h + d);
  return {I0.imag(), (-d * I0).imag(), (-2.0 * d * h + d * d * I0).imag()};
}

// Re int_0^L ln|w - (c1 + s e)| ds in the segment's own frame: V = (w - c) conj(e) runs along
// a horizontal line, never across the cut of ln.
double log_integral(cdouble w, cdouble c1, cdouble c2, cdouble e) {
  const cdouble V1 = (w - c1) * std::conj(e), V2 = (w - c2) * std::conj(e);
  return -(v_log_v(V2) - v_log_v(V1)).real();
}

// Rankine part (ln r1 - ln r2) of one segment c1 -> c2 seen from w: single layer, double
// layer with the normal to the right of c1 -> c2, and d/dw of the single layer.
struct RankineInfluence {
  double single;
  double double_layer;
  cdouble derivative;
};

RankineInfluence rankine_segment(cdouble w, cdouble c1, cdouble c2, bool self) {
  const cdouble d = c2 - c1;
  const cdouble e = d / std::abs(d);
  const cdouble wi = std::conj(w);  // ln|w - conj c| = ln|conj w - c|
  RankineInfluence r;
  r.single = log_integral(w, c1, c2, e) - log_integral(wi, c1, c2, e);
  const double direct_angle = self ? 0.0 : std::arg((c2 - w) / (c1 - w));  // flat: 0 on itself
  r.double_layer = direct_angle - std::arg((c2 - wi) / (c1 - wi));
  // Source velocity: the ln part's normal derivative is +pi from the fluid side on itself.
  const cdouble log_ratio = self ? cdouble(0.0, -kPi) : std::log((w - c2) / (w - c1));
  r.derivative = -std::conj(e) * log_ratio + e * std::log((w - std::conj(c2)) / (w - std::conj(c1)));
  return r;
}

}  // namespace

void FrankOptions::validate() const {
  auto fail = [](const std::string& key, const std::string& value, const std::string& msg) {
    throw InputError(SourceLocation{"FrankOptions", 0}, key, value, msg);
  };
  if (segments < 4 || segments > 2000) fail("segments", std::to_string(segments), "must be between 4 and 2000");
  if (!(corner_angle_deg > 0.0 && corner_angle_deg < 180.0))
    fail("corner_angle_deg", format_number(corner_angle_deg), "must be in (0, 180) degrees");
  if (waterline_points < 0 || waterline_points > 2000)
    fail("waterline_points", std::to_string(waterline_points), "must be between 0 (automatic) and 2000");
  if (!std::isfinite(roll_axis_z)) fail("roll_axis_z", format_number(roll_axis_z), "must be a finite number (m)");
}

FrankSolver::FrankSolver(Section section, const FrankOptions& options)
    : section_(std::move(section)), options_(options) {
  options_.validate();
  properties_ = section_properties(section_);
  if (section_.kind == SectionKind::degenerate) return;
  segments_ = discretize(section_, options_.segments, options_.spacing, options_.corner_angle_deg);
  const int N = segments_.size();
  const bool source = options_.formulation == Formulation::source;
  // Interior waterline: only a surface-piercing section has one.
  if (section_.kind == SectionKind::surface_piercing && options_.irregular_fix != IrregularFrequencyFix::none) {
    const double half_beam = 0.5 * properties_.beam;
    const double density = source ? 0.5 : 0.25;  // per body segment, along the half beam
    lid_count_ = options_.waterline_points > 0
                     ? options_.waterline_points
                     : std::max(source ? 3 : 2, static_cast<int>(std::lround(density * N * half_beam / properties_.girth)));
    if (source) {
      for (int k = 0; k <= lid_count_; ++k) lid_nodes_.push_back(half_beam * k / lid_count_);
    } else {
      for (int k = 1; k <= lid_count_; ++k) lid_nodes_.push_back(half_beam * k / (lid_count_ + 1));
    }
  }
  const int M = lid_count_;
  for (int s = 0; s < 2; ++s) {
    rankine_single_[s] = Eigen::MatrixXd::Zero(N + M, N);
    rankine_double_[s] = Eigen::MatrixXd::Zero(N + M, N);
    rankine_normal_[s] = Eigen::MatrixXd::Zero(N, N);
  }
  for (int p = 0; p < N + M; ++p) {
    if (p < N) field_.push_back(to_complex(segments_.midpoints[p]));
    else if (source) field_.emplace_back(0.5 * (lid_nodes_[p - N] + lid_nodes_[p - N + 1]), 0.0);
    else field_.emplace_back(lid_nodes_[p - N], 0.0);
  }
  for (const Vector2d& q : segments_.nodes) nodes_.push_back(to_complex(q));
  if (source)
    for (double y : lid_nodes_) nodes_.emplace_back(y, 0.0);
  // ln(-U) per (field point, node) when the table is not too big (N up to ~700).
  const std::size_t pairs = field_.size() * nodes_.size();
  if (pairs <= 1000000) {
    log_direct_.resize(pairs);
    log_mirror_.resize(pairs);
    std::vector<cdouble> minus_u[2] = {std::vector<cdouble>(pairs), std::vector<cdouble>(pairs)};
    for (std::size_t p = 0; p < field_.size(); ++p)
      for (std::size_t k = 0; k < nodes_.size(); ++k) {
        const std::size_t i = p * nodes_.size() + k;
        minus_u[0][i] = kI * (field_[p] - std::conj(nodes_[k]));  // -U
        minus_u[1][i] = kI * (field_[p] + nodes_[k]);
        log_direct_[i] = std::log(minus_u[0][i]);
        log_mirror_[i] = std::log(minus_u[1][i]);
      }
    for (int m = 0; m < 2; ++m) {
      std::vector<int>& order = pair_order_[m];
      order.resize(pairs);
      std::vector<double> size(pairs);
      for (std::size_t i = 0; i < pairs; ++i) order[i] = static_cast<int>(i), size[i] = std::abs(minus_u[m][i]);
      std::sort(order.begin(), order.end(), [&](int a, int b) { return size[a] < size[b]; });
      pair_abs_[m].resize(pairs), pair_xr_[m].resize(pairs), pair_xi_[m].resize(pairs);
      for (std::size_t j = 0; j < pairs; ++j) {
        pair_abs_[m][j] = size[order[j]];
        pair_xr_[m][j] = minus_u[m][order[j]].real();
        pair_xi_[m][j] = minus_u[m][order[j]].imag();
      }
    }
  }
  for (int p = 0; p < N + M; ++p) {
    const cdouble w = field_[p];
    for (int j = 0; j < N; ++j) {
      const cdouble c1 = to_complex(segments_.nodes[j]), c2 = to_complex(segments_.nodes[j + 1]);
      const RankineInfluence direct = rankine_segment(w, c1, c2, p == j);
      // The mirror image runs -conj(c1) -> -conj(c2) with the fluid on its left.
      const RankineInfluence mirror = rankine_segment(w, -std::conj(c1), -std::conj(c2), false);
      for (int s = 0; s < 2; ++s) {
        const double sign = s == 0 ? 1.0 : -1.0;
        rankine_single_[s](p, j) = direct.single + sign * mirror.single;
        rankine_double_[s](p, j) = direct.double_layer - sign * mirror.double_layer;
        if (p < N) {
          const cdouble n = to_complex(segments_.normals[p]);
          rankine_normal_[s](p, j) = (n * direct.derivative).real() + sign * (n * mirror.derivative).real();
        }
      }
    }
  }

  // Generalised normals at the midpoints (their rates along the segments below).
  const double z0 = options_.roll_axis_z;
  Eigen::MatrixXd n_mid(N, 3), n_rate = Eigen::MatrixXd::Zero(N, 3);
  for (int i = 0; i < N; ++i) {
    const Vector2d& m = segments_.midpoints[i];
    const Vector2d& n = segments_.normals[i];
    n_mid(i, kSway) = n.x();
    n_mid(i, kHeave) = n.y();
    n_mid(i, kRoll) = -(m.y() - z0) * n.x() + m.x() * n.y();
  }
  for (int s = 0; s < 2; ++s) {
    force_weights_[s].resize(3, N);
    for (int i = 0; i < N; ++i) force_weights_[s].col(i) = 2.0 * segments_.lengths[i] * n_mid.row(i).transpose();
  }
  if (source || options_.shape == PotentialShape::constant) return;

  // Quadratic potential on each segment through the midpoint values of it and its two
  // neighbours (Lagrange interpolation in girth, the derivatives taken at its midpoint), the
  // neighbours taken along the same smooth piece of the contour: the potential is continuous
  // at a corner but its derivative is not (r^{2/3} at a right-angled bilge). At the keel the
  // mirror image continues the piece (phi(-y) = +-phi(y)) unless the keel is a corner; at a
  // piece's end the stencil is one-sided. A higher-order panel method with the unknowns of
  // the low-order one (cf. Hess 1973 for higher-order panels in 2-D; Frank 1967 for the
  // original constant-strength segments).
  std::vector<double> sigma(N);
  double girth = 0.0;
  for (int i = 0; i < N; ++i) {
    sigma[i] = girth + 0.5 * segments_.lengths[i];
    girth += segments_.lengths[i];
  }
  std::vector<int> piece(N, 0);
  bool keel_corner = false, top_corner = false;
  for (int c : segments_.corners) {
    if (c == 0) keel_corner = true;
    else if (c == N) top_corner = true;
    else
      for (int i = c; i < N; ++i) ++piece[i];
  }
  // PotentialShape::automatic: the constant shape when no piece of the contour is straight
  // (every node within 1e-9 of the piece's length from its chord), else the quadratic one on
  // every piece (on a hard-chine section it beats both the constant shape and a mix).
  if (options_.shape == PotentialShape::automatic) {
    bool straight_piece = false;
    for (int k = 0, i = 0; i < N; ++k) {
      const int i0 = i;
      while (i < N && piece[i] == k) ++i;
      const Vector2d a = segments_.nodes[i0], chord = segments_.nodes[i] - a;
      double off = 0.0;
      for (int m = i0 + 1; m < i; ++m) {
        const Vector2d d = segments_.nodes[m] - a;
        off = std::max(off, std::abs(chord.x() * d.y() - chord.y() * d.x()) / chord.norm());
      }
      straight_piece = straight_piece || off <= 1e-9 * chord.norm();
    }
    if (!straight_piece) return;
  }
  quadratic_ = true;
  const bool submerged = section_.kind == SectionKind::submerged;
  struct Point {
    int index;
    double sigma, factor;
  };
  for (int s = 0; s < 2; ++s) {
    const double sign = s == 0 ? 1.0 : -1.0;
    // The point at girth position i (i < 0 or >= N: the mirror images), if on j's piece.
    auto point = [&](int j, int i, Point& out) {
      if (i >= 0 && i < N) {
        if (piece[i] != piece[j]) return false;
        out = {i, sigma[i], 1.0};
        return true;
      }
      if (i < 0) {
        const int g = -i - 1;
        if (keel_corner || g >= N || piece[g] != piece[j]) return false;
        out = {g, -sigma[g], sign};
        return true;
      }
      const int g = 2 * N - 1 - i;
      if (!submerged || top_corner || g < 0 || piece[g] != piece[j]) return false;
      out = {g, 2.0 * girth - sigma[g], sign};
      return true;
    };
    stencils_[s].assign(N, Stencil{});
    for (int j = 0; j < N; ++j) {
      Point l1, l2, r1, r2;
      const bool hl1 = point(j, j - 1, l1), hr1 = point(j, j + 1, r1);
      const bool hl2 = hl1 && point(j, j - 2, l2), hr2 = hr1 && point(j, j + 2, r2);
      std::vector<Point> pts{{j, sigma[j], 1.0}};
      if (hl1 && hr1) pts = {l1, pts[0], r1};
      else if (hr2) pts = {pts[0], r1, r2};
      else if (hl2) pts = {l2, l1, pts[0]};
      else if (hl1) pts = {l1, pts[0]};
      else if (hr1) pts = {pts[0], r1};
      Stencil& st = stencils_[s][j];
      const double x0 = sigma[j];
      for (std::size_t a = 0; a < pts.size() && pts.size() > 1; ++a) {
        double den = 1.0, first = 0.0;
        for (std::size_t b = 0; b < pts.size(); ++b)
          if (b != a) den *= pts[a].sigma - pts[b].sigma;
        if (pts.size() == 3) {
          for (std::size_t b = 0; b < 3; ++b)
            if (b != a) first += x0 - pts[b].sigma;
          st.second[a] = pts[a].factor / den;
        } else {
          first = 1.0;
        }
        st.index[a] = pts[a].index;
        st.first[a] = pts[a].factor * first / den;
      }
    }
  }
  // The first and second moments of the Rankine double layer, carried to the unknowns by the
  // stencils: rankine_double_ then multiplies the midpoint values directly.
  // Segment j in its own frame: half-length h, unit direction e, midpoint mid, and the same
  // for its mirror image in y = 0 (em, mm).
  struct Frame {
    double h;
    cdouble e, mid, em, mm;
  };
  auto frame = [&](int j) {
    const cdouble c1 = to_complex(segments_.nodes[j]), c2 = to_complex(segments_.nodes[j + 1]);
    const double h = 0.5 * segments_.lengths[j];
    const cdouble e = (c2 - c1) / (2.0 * h), mid = 0.5 * (c1 + c2);
    return Frame{h, e, mid, -std::conj(e), -std::conj(mid)};
  };
  for (int p = 0; p < N + M; ++p) {
    const cdouble w = field_[p];
    for (int j = 0; j < N; ++j) {
      const auto [h, e, mid, em, mm] = frame(j);
      const std::array<double, 3> d = log_double_moments(w, mid, e, h, p == j),
                                  di = log_double_moments(std::conj(w), mid, e, h, false),
                                  m = log_double_moments(w, mm, em, h, false),
                                  mi = log_double_moments(std::conj(w), mm, em, h, false);
      for (int s = 0; s < 2; ++s) {
        const double sign = s == 0 ? 1.0 : -1.0;
        const double k1 = (d[1] - di[1]) - sign * (m[1] - mi[1]), k2 = (d[2] - di[2]) - sign * (m[2] - mi[2]);
        const Stencil& st = stencils_[s][j];
        for (int a = 0; a < 3; ++a) rankine_double_[s](p, st.index[a]) += k1 * st.first[a] + k2 * st.second[a];
      }
    }
  }
  // Roll: n_4 = y n_z - (z - z0) n_y varies along a segment even where the normal does not
  // (on a flat side, at -1 per metre). Its rate is taken from the midpoint values by the same
  // stencils as the potential's, so that it is that of the contour the segments stand for:
  // -1 on the sides of a box, 0 on a circle (where n_4 = 0 and a chord's own rate is an
  // artefact of the straight segments). The right-hand side gains int ln(r1/r2) (t n_4') ds.
  roll_rate_ = Eigen::VectorXd::Zero(N);
  for (int j = 0; j < N; ++j)
    for (int a = 0; a < 3; ++a) roll_rate_(j) += stencils_[1][j].first[a] * n_mid(stencils_[1][j].index[a], kRoll);
  n_rate.col(kRoll) = roll_rate_;
  rankine_roll_rate_ = Eigen::VectorXd::Zero(N + M);
  for (int p = 0; p < N + M; ++p) {
    const cdouble w = field_[p];
    for (int j = 0; j < N; ++j) {
      const auto [h, e, mid, em, mm] = frame(j);
      const double direct = log_single_moment(w, mid, e, h) - log_single_moment(std::conj(w), mid, e, h);
      const double mirror = log_single_moment(w, mm, em, h) - log_single_moment(std::conj(w), mm, em, h);
      rankine_roll_rate_(p) += (direct - mirror) * roll_rate_(j);  // antisymmetric
    }
  }
  // Forces: int t n_j ds and int t^2 n_j ds on each segment (n_j linear in t).
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < N; ++i) {
      const double L = segments_.lengths[i], c = 2.0 * L * L * L / 12.0;
      const Stencil& st = stencils_[s][i];
      for (int a = 0; a < 3; ++a)
        force_weights_[s].col(st.index[a]) +=
            c * (st.first[a] * n_rate.row(i).transpose() + st.second[a] * n_mid.row(i).transpose());
    }
}

SectionHydrodynamics FrankSolver::solve(double omega, const Environment& env, SectionPotentials* potentials) const {
  Workspace work;
  return solve(omega, env, potentials, work);
}

SectionHydrodynamics FrankSolver::solve(double omega, const Environment& env, SectionPotentials* potentials,
                                        Workspace& work) const {
  env.validate();
  if (!env.deep_water())
    throw InputError(SourceLocation{section_.name, 0}, "depth", format_number(env.depth),
                     "the Frank solver is for deep water only (depth = inf)");
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError(SourceLocation{section_.name, 0}, "omega", format_number(omega), "must be > 0 rad/s");
  SectionHydrodynamics out;
  out.omega = omega;
  const double nu = omega * omega / env.g;
  out.wave_number = nu;
  const double rho = env.rho;
  if (section_.kind == SectionKind::degenerate) {
    if (potentials) *potentials = SectionPotentials{omega, {}, {}, {}};
    return out;
  }
  const bool source = options_.formulation == Formulation::source;
  const bool quadratic = quadratic_;
  const int N = segments_.size();
  const int M = lid_count_;
  const int P = N + M;                 // collocation points: body midpoints, then waterline
  const int C = source ? N + M : N;    // unknowns: one per segment (body, then lid sources)
  const std::vector<Vector2d>& mid = segments_.midpoints;

  // Segment end points: body nodes, then (source) the lid nodes; column col runs from node
  // first(col) to first(col) + 1.
  const std::vector<cdouble>& nodes = nodes_;
  const int node_count = static_cast<int>(nodes.size());
  auto first = [&](int col) { return col < N ? col : col + 1; };
  std::vector<cdouble> dir(C);
  std::vector<double> len(C);
  for (int col = 0; col < C; ++col) {
    const cdouble d = nodes[first(col) + 1] - nodes[first(col)];
    len[col] = std::abs(d);
    dir[col] = d / len[col];
  }

  // Wave terms at every (field point p, node k), direct and mirror: u = nu U with
  // U = -i (w - conj c) and -i (w + c). e^u separates: e^{-i nu w} e^{i nu conj c}.
  const std::size_t pairs = static_cast<std::size_t>(P) * node_count;
  std::vector<cdouble>&Hd = work.Hd, &Kd = work.Kd, &Ed = work.Ed, &Hm = work.Hm, &Km = work.Km, &Em = work.Em;
  for (std::vector<cdouble>* v : {&Hd, &Kd, &Ed, &Hm, &Km, &Em}) v->resize(pairs);
  {
    std::vector<cdouble>&ew = work.ew, &ecd = work.ecd, &ecm = work.ecm;
    ew.resize(P), ecd.resize(node_count), ecm.resize(node_count);
    for (int p = 0; p < P; ++p) ew[p] = std::exp(-kI * nu * field_[p]);
    for (int k = 0; k < node_count; ++k) {
      ecd[k] = std::exp(kI * nu * std::conj(nodes[k]));
      ecm[k] = std::exp(-kI * nu * nodes[k]);
    }
    const double log_nu = std::log(nu);
    const bool have_logs = !log_direct_.empty();
    constexpr double kBucket[] = {0.75, 1.5, 2.5, 3.5, 4.75, kSeriesRadius};
    for (int mirror = 0; mirror < 2 && have_logs; ++mirror) {
      // Fast path: pairs sorted by |U|, so the series points (nu |U| <= 6) are a prefix and
      // each bucket of |u| a contiguous range.
      std::vector<cdouble>& H = mirror ? Hm : Hd;
      std::vector<cdouble>& K = mirror ? Km : Kd;
      std::vector<cdouble>& E = mirror ? Em : Ed;
      const std::vector<cdouble>& ec = mirror ? ecm : ecd;
      const std::vector<cdouble>& L = mirror ? log_mirror_ : log_direct_;
      for (int p = 0; p < P; ++p) {
        const double ar = ew[p].real(), ai = ew[p].imag();
        for (int k = 0; k < node_count; ++k) {
          const std::size_t i = static_cast<std::size_t>(p) * node_count + k;
          E[i] = cdouble(ar * ec[k].real() - ai * ec[k].imag(), ar * ec[k].imag() + ai * ec[k].real());
          K[i] = L[i] + log_nu;  // ln(-u) = ln(nu) + ln(-U)
        }
      }
      const std::vector<double>& size = pair_abs_[mirror];
      const std::vector<int>& order = pair_order_[mirror];
      const std::size_t n_series =
          static_cast<std::size_t>(std::upper_bound(size.begin(), size.end(), kSeriesRadius / nu) - size.begin());
      SeriesBatch& b = work.batch[0];
      b.xr.resize(n_series), b.xi.resize(n_series);
      for (std::size_t j = 0; j < n_series; ++j) b.xr[j] = nu * pair_xr_[mirror][j], b.xi[j] = nu * pair_xi_[mirror][j];
      b.tr = b.xr, b.ti = b.xi, b.sr = b.xr, b.si = b.xi;
      std::size_t start = 0;
      for (double edge : kBucket) {
        const std::size_t end = std::min(
            n_series, static_cast<std::size_t>(std::upper_bound(size.begin(), size.end(), edge / nu) - size.begin()));
        if (end > start) {
          series_terms(end - start, series_term_count(nu * size[end - 1]), b.xr.data() + start, b.xi.data() + start,
                       b.tr.data() + start, b.ti.data() + start, b.sr.data() + start, b.si.data() + start);
          start = end;
        }
      }
      for (std::size_t j = 0; j < n_series; ++j) {
        const int i = order[j];
        H[i] = -E[i] * (kEulerGamma + K[i] + cdouble(b.sr[j], b.si[j]));
      }
      for (std::size_t j = n_series; j < pairs; ++j) {
        const int i = order[j];
        H[i] = wave_h(-nu * cdouble(pair_xr_[mirror][j], pair_xi_[mirror][j]), E[i]);
      }
      for (std::size_t i = 0; i < pairs; ++i) K[i] += H[i];  // K = H + ln(-u)
    }
    SeriesBatch* batch = work.batch;  // by |u|: fewer terms for the small ones
    for (int mirror = 0; mirror < 2 && !have_logs; ++mirror) {  // large N: no tables
      std::vector<cdouble>& H = mirror ? Hm : Hd;
      std::vector<cdouble>& K = mirror ? Km : Kd;
      std::vector<cdouble>& E = mirror ? Em : Ed;
      for (int bi = 0; bi < 6; ++bi) batch[bi].clear();
      for (int p = 0; p < P; ++p)
        for (int k = 0; k < node_count; ++k) {
          const std::size_t i = static_cast<std::size_t>(p) * node_count + k;
          const cdouble U = mirror ? -kI * (field_[p] + nodes[k]) : -kI * (field_[p] - std::conj(nodes[k]));
          const cdouble u = nu * U;
          E[i] = ew[p] * (mirror ? ecm[k] : ecd[k]);
          K[i] = std::log(-u);  // ln(-u)
          const double r = std::sqrt(std::norm(u));
          if (r <= kSeriesRadius) {
            int b = 0;
            while (r > kBucket[b]) ++b;
            batch[b].add(static_cast<int>(i), -u, r);
          } else {
            H[i] = wave_h(u, E[i]);
          }
        }
      for (int bi = 0; bi < 6; ++bi) {
        SeriesBatch& b = batch[bi];
        b.sum();
        for (std::size_t j = 0; j < b.index.size(); ++j) {
          const int i = b.index[j];
          H[i] = -E[i] * (kEulerGamma + K[i] + cdouble(b.sr[j], b.si[j]));
        }
      }
      for (std::size_t i = 0; i < pairs; ++i) K[i] += H[i];  // K = H + ln(-u)
    }
    if (quadratic) {
      work.Ld.resize(pairs), work.Lm.resize(pairs);
      for (int mirror = 0; mirror < 2; ++mirror) {
        const std::vector<cdouble>& H = mirror ? Hm : Hd;
        const std::vector<cdouble>& K = mirror ? Km : Kd;
        std::vector<cdouble>& Lam = mirror ? work.Lm : work.Ld;
        for (int p = 0; p < P; ++p)
          for (int k = 0; k < node_count; ++k) {
            const std::size_t i = static_cast<std::size_t>(p) * node_count + k;
            const cdouble u = nu * (mirror ? -kI * (field_[p] + nodes[k]) : -kI * (field_[p] - std::conj(nodes[k])));
            Lam[i] = K[i] + u * (K[i] - H[i] - 1.0);  // K + u (ln(-u) - 1)
          }
      }
    }
  }

  // Influence matrices of the symmetric (0) and antisymmetric (1) problems, real parts:
  // single layer (P x C), double layer (P x N, potential) or field normal velocity (N x C,
  // source). The imaginary parts come from G_I = 2 pi e^{nu(z + zeta)} cos(nu(y - eta)),
  // which is separable: with the mirror image it is 4 pi e^{nu z} cos(nu y) e^{nu zeta}
  // cos(nu eta) (symmetric) or the same with sines, so each imaginary part is a rank-one
  // matrix f_p x g_col (below) and never needs the pairwise terms.
  Eigen::MatrixXd* single_re = work.single_re;
  Eigen::MatrixXd* layer_re = work.layer_re;
  for (int s = 0; s < 2; ++s) {
    single_re[s].resize(P, C);
    layer_re[s].resize(source ? N : P, source ? C : N);
    if (quadratic) work.wave1[s].resize(P, N), work.wave2[s].resize(P, N);
  }
  Eigen::VectorXd wave_roll_rate = Eigen::VectorXd::Zero(quadratic ? P : 0);
  for (int p = 0; p < P; ++p) {
    const cdouble* hd = Hd.data() + static_cast<std::size_t>(p) * node_count;
    const cdouble* kd = Kd.data() + static_cast<std::size_t>(p) * node_count;
    const cdouble* hm = Hm.data() + static_cast<std::size_t>(p) * node_count;
    const cdouble* km = Km.data() + static_cast<std::size_t>(p) * node_count;
    const cdouble* ld = quadratic ? work.Ld.data() + static_cast<std::size_t>(p) * node_count : nullptr;
    const cdouble* lm = quadratic ? work.Lm.data() + static_cast<std::size_t>(p) * node_count : nullptr;
    const bool body = p < N;
    const cdouble n = body ? to_complex(segments_.normals[p]) : cdouble(0.0, 0.0);
    const double two_nu = 2.0 / nu;
    for (int col = 0; col < C; ++col) {
      const int a = first(col), b = a + 1;
      const double er = dir[col].real(), ei = dir[col].imag();
      const bool body_column = col < N;
      // Single layer Re(-2 int H ds), int H ds = -i e / nu [K] (mirror: direction -conj e):
      // -2/nu Im(e dK) and 2/nu Im(conj(e) dK), written out (no complex products).
      const double dkr = kd[b].real() - kd[a].real(), dki = kd[b].imag() - kd[a].imag();
      const double mkr = km[b].real() - km[a].real(), mki = km[b].imag() - km[a].imag();
      const double sd = -two_nu * (er * dki + ei * dkr);
      const double sm = two_nu * (er * mki - ei * mkr);
      single_re[0](p, col) = (body_column ? rankine_single_[0](p, col) : 0.0) + sd + sm;
      single_re[1](p, col) = (body_column ? rankine_single_[1](p, col) : 0.0) + sd - sm;
      if (source && body) {  // field velocity Re{n d/dw (-2 int H ds)} = Re{2 n e [H]}
        const cdouble e(er, ei);
        const double nd = 2.0 * (n * e * (hd[b] - hd[a])).real();
        const double nm = -2.0 * (n * std::conj(e) * (hm[b] - hm[a])).real();
        layer_re[0](p, col) = (body_column ? rankine_normal_[0](p, col) : 0.0) + nd + nm;
        layer_re[1](p, col) = (body_column ? rankine_normal_[1](p, col) : 0.0) + nd - nm;
      } else if (!source) {  // double layer Re(-2 i [H]), the mirror with the fluid on its left
        const double dd = 2.0 * (hd[b] - hd[a]).imag();
        const double dm = -2.0 * (hm[b] - hm[a]).imag();
        layer_re[0](p, col) = rankine_double_[0](p, col) + dd + dm;
        layer_re[1](p, col) = rankine_double_[1](p, col) + dd - dm;
        if (quadratic) {
          // Moments int t^m dH/dn ds = i int t^m dH/ds ds, by parts with int H ds = [K]/g and
          // int K ds = [Lambda]/g (g = du/ds: i nu conj(e), mirror -i nu e), t from the midpoint:
          //   m = 1: i (h (H_b + H_a) - S0),  m = 2: i (h^2 (H_b - H_a) - 2 S1),
          //   S0 = int H ds,  S1 = int t H ds = h (F_b + F_a) - [Lambda]/g^2,  F = K/g.
          const double h = 0.5 * len[col];
          auto moments = [&](const cdouble* H, const cdouble* K, const cdouble* Lam, cdouble inv_g, double& m1, double& m2,
                             double& s1) {
            const cdouble Fa = K[a] * inv_g, Fb = K[b] * inv_g;
            const cdouble S1 = h * (Fb + Fa) - (Lam[b] - Lam[a]) * (inv_g * inv_g);
            m1 = 2.0 * (h * (H[b] + H[a]) - (Fb - Fa)).imag();  // Re(-2 i X) = 2 Im X
            m2 = 2.0 * (h * h * (H[b] - H[a]) - 2.0 * S1).imag();
            s1 = -2.0 * S1.real();
          };
          const cdouble e(er, ei);
          double d1, d2, m1, m2, sd1, sm1;
          moments(hd, kd, ld, -kI * e / nu, d1, d2, sd1);  // 1/g = 1/(i nu conj e) = -i e/nu
          moments(hm, km, lm, kI * std::conj(e) / nu, m1, m2, sm1);  // the mirror, fluid on its left: -
          wave_roll_rate(p) += (sd1 - sm1) * roll_rate_(col);
          work.wave1[0](p, col) = d1 - m1, work.wave1[1](p, col) = d1 + m1;
          work.wave2[0](p, col) = d2 - m2, work.wave2[1](p, col) = d2 + m2;
        }
      }
    }
  }

  // The wave double layer's moments carried to the unknowns by the quadratic stencils.
  if (quadratic)
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < N; ++j) {
        const Stencil& st = stencils_[s][j];
        for (int a = 0; a < 3; ++a)
          layer_re[s].col(st.index[a]) += st.first[a] * work.wave1[s].col(j) + st.second[a] * work.wave2[s].col(j);
      }

  // Normal velocities on the body (columns): symmetric heave, diffraction; antisymmetric
  // sway, roll, diffraction. Incident wave toward +y: phi_I = (i g/omega) e^{nu z} e^{-i nu y}.
  const double z0 = options_.roll_axis_z;
  const double gw = env.g / omega;
  Eigen::MatrixXcd q_sym(N, 2), q_anti(N, 3);
  Eigen::VectorXcd phi_inc_sym(N), phi_inc_anti(N);
  for (int i = 0; i < N; ++i) {
    const double y = mid[i].x(), z = mid[i].y();
    const double ny = segments_.normals[i].x(), nz = segments_.normals[i].y();
    const double ez = std::exp(nu * z), cs = std::cos(nu * y), sn = std::sin(nu * y);
    q_sym(i, 0) = nz;
    q_anti(i, 0) = ny;
    q_anti(i, 1) = -(z - z0) * ny + y * nz;
    phi_inc_sym(i) = kI * gw * ez * cs;  // (i g/omega) e^{nu z} cos(nu y)
    phi_inc_anti(i) = gw * ez * sn;      // (i g/omega) e^{nu z} (-i sin(nu y))
    q_sym(i, 1) = -kI * gw * nu * ez * (-sn * ny + cs * nz);
    q_anti(i, 2) = -gw * nu * ez * (cs * ny + sn * nz);
  }

  // Far field: psi -> 2 pi i M^+ e^{nu z - i nu y} (y -> +inf); per segment the integrals
  // J+ = int e^{i nu conj c} ds and J- = int e^{-i nu c} ds (the mirror's J+).
  Eigen::VectorXcd Jp(C), Jm(C);
  for (int col = 0; col < C; ++col) {
    const cdouble c1 = nodes[first(col)];
    Jp(col) = std::exp(kI * nu * std::conj(c1)) * len[col] * phi1(kI * nu * len[col] * std::conj(dir[col]));
    Jm(col) = std::exp(-kI * nu * c1) * len[col] * phi1(-kI * nu * len[col] * dir[col]);
  }

  // Rank-one imaginary parts. Field factors f_p: Re e^{-i nu w} (symmetric), Re(i e^{-i nu w})
  // (antisymmetric), and their normal derivatives at the body points (source formulation);
  // column factors: 2 pi int (e^{i nu conj c} +/- e^{-i nu c}) ds = 2 pi (J+ +/- J-) for
  // the single layer (real, resp. imaginary), 2 pi i nu (conj(n) J+ -/+ n J-) for the
  // double layer (n of the column segment; the mirror's normal is -conj n).
  Eigen::VectorXd field_factor[2], normal_factor[2], single_factor[2], double_factor[2];
  for (int s = 0; s < 2; ++s) {
    field_factor[s].resize(P), normal_factor[s].resize(N);
    single_factor[s].resize(C), double_factor[s].resize(N);
  }
  for (int p = 0; p < P; ++p) {
    const cdouble f = work.ew[p];  // e^{-i nu w_p}
    field_factor[0](p) = f.real();
    field_factor[1](p) = (kI * f).real();
    if (p < N) {
      const cdouble df = -kI * nu * to_complex(segments_.normals[p]) * f;  // d/dn of e^{-i nu w}
      normal_factor[0](p) = df.real();
      normal_factor[1](p) = (kI * df).real();
    }
  }
  for (int col = 0; col < C; ++col) {
    single_factor[0](col) = 2.0 * kPi * (Jp(col) + Jm(col)).real();
    single_factor[1](col) = 2.0 * kPi * ((Jp(col) - Jm(col)) / kI).real();
    if (col < N) {
      const cdouble n = to_complex(segments_.normals[col]);
      double_factor[0](col) = 2.0 * kPi * (kI * nu * (std::conj(n) * Jp(col) - n * Jm(col))).real();
      double_factor[1](col) = 2.0 * kPi * (kI * nu * (std::conj(n) * Jp(col) + n * Jm(col)) / kI).real();
    }
  }
  // Quadratic shape: the moments int t^m e^{i nu conj c} ds and int t^m e^{-i nu c} ds (m = 1, 2)
  // for the rank-one parts and the far field.
  Eigen::MatrixX2cd Jp12, Jm12;
  if (quadratic) {
    Jp12.resize(N, 2), Jm12.resize(N, 2);
    for (int col = 0; col < N; ++col) {
      const cdouble centre = 0.5 * (nodes[col] + nodes[col + 1]);
      const double h = 0.5 * len[col];
      const std::array<cdouble, 3> p = exp_moments(kI * nu * std::conj(dir[col]), h),
                                   m = exp_moments(-kI * nu * dir[col], h);
      const cdouble fp = std::exp(kI * nu * std::conj(centre)), fm = std::exp(-kI * nu * centre);
      Jp12(col, 0) = fp * p[1], Jp12(col, 1) = fp * p[2];
      Jm12(col, 0) = fm * m[1], Jm12(col, 1) = fm * m[2];
    }
    for (int col = 0; col < N; ++col) {
      const cdouble n = to_complex(segments_.normals[col]);
      for (int mo = 0; mo < 2; ++mo) {
        const double d0 = 2.0 * kPi * (kI * nu * (std::conj(n) * Jp12(col, mo) - n * Jm12(col, mo))).real();
        const double d1 = 2.0 * kPi * (kI * nu * (std::conj(n) * Jp12(col, mo) + n * Jm12(col, mo)) / kI).real();
        for (int s = 0; s < 2; ++s) {
          const Stencil& st = stencils_[s][col];
          for (int a = 0; a < 3; ++a)
            double_factor[s](st.index[a]) += (mo == 0 ? st.first[a] : st.second[a]) * (s == 0 ? d0 : d1);
        }
      }
    }
  }
  // The slope and curvature of phi on every segment (quadratic shape), per column of phi.
  auto shape_terms = [&](int s, const Eigen::MatrixXcd& phi, Eigen::MatrixXcd& slope, Eigen::MatrixXcd& curve) {
    slope.setZero(phi.rows(), phi.cols()), curve.setZero(phi.rows(), phi.cols());
    for (int j = 0; j < N; ++j) {
      const Stencil& st = stencils_[s][j];
      for (int a = 0; a < 3; ++a) {
        slope.row(j) += st.first[a] * phi.row(st.index[a]);
        curve.row(j) += st.second[a] * phi.row(st.index[a]);
      }
    }
  };

  double worst = 1.0;
  // Returns the potentials at the body midpoints and M^+ for every right-hand side.
  // `total`: column `total_col` of q is the beam-sea diffraction problem, solved instead for
  // the total potential phi_T = phi_I + phi_D (dphi_T/dn = 0), right-hand side `total`.
  auto solve_problem = [&](int s, const Eigen::MatrixXcd& q, Eigen::MatrixXcd& phi, Eigen::VectorXcd& m_plus,
                           int total_col = -1, const Eigen::VectorXcd& total = {}) {
    const double sign = s == 0 ? 1.0 : -1.0;
    const Eigen::VectorXd& f = field_factor[s];
    if (!source) {
      // A = Ar + i f d^T (P x N), b = S q = Sr q + i f (w^T q).
      Eigen::MatrixXd& Ar = work.Ar;
      Ar = layer_re[s];
      for (int i = 0; i < N; ++i) Ar(i, i) += kPi;
      const Eigen::VectorXd& d = double_factor[s];
      // Real matrix times complex vectors as two real products.
      auto real_times = [](const auto& R, const Eigen::MatrixXcd& X) {
        const Eigen::MatrixXd re = R * X.real(), im = R * X.imag();
        Eigen::MatrixXcd product(re.rows(), re.cols());
        product.real() = re, product.imag() = im;
        return product;
      };
      const Eigen::RowVectorXcd wq = real_times(single_factor[s].transpose(), q);
      Eigen::MatrixXcd rhs = real_times(single_re[s], q);
      rhs += kI * f.cast<cdouble>() * wq;
      if (quadratic && s == 1) {  // roll's linear part: int G t n_4' ds
        cdouble imag = 0.0;
        for (int j = 0; j < N; ++j) imag += 2.0 * kPi * ((Jp12(j, 0) - Jm12(j, 0)) / kI).real() * roll_rate_(j);
        rhs.col(1) += (rankine_roll_rate_ + wave_roll_rate).cast<cdouble>() + kI * imag * f.cast<cdouble>();
      }
      if (total_col >= 0) rhs.col(total_col) = total;
      double cond = 1.0;
      if (M == 0) {  // square: LU
        const Eigen::MatrixXcd A = Ar.cast<cdouble>() + kI * (f * d.transpose()).cast<cdouble>();
        const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
        const double rcond = lu.rcond();
        cond = rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
        if (cond < 1e15) phi = lu.solve(rhs);
      } else {
        // Least squares through the normal equations A^H A phi = A^H b (NUMERICS.md: A^H A,
        // never the plain transpose). A is well conditioned once the interior-waterline rows
        // are in (condition ~1-10), so squaring it costs little accuracy. With A = Ar + i f d^T:
        //   A^H A = Ar^T Ar + (f.f) d d^T + i (a d^T - d a^T),  a = Ar^T f,
        //   A^H b = Ar^T b - i d (f.b).
        // The real part R' = Ar^T Ar + (f.f) d d^T is symmetric positive definite (x^T R' x =
        // |A x|^2 for real x), so: a real Cholesky of R' and Woodbury for the rank-two
        // imaginary part i U C U^T, U = [a, d], C = [[0, i], [-i, 0]] (C^-1 = C):
        //   H^-1 y = R'^-1 y - Z S^-1 U^T R'^-1 y,  Z = R'^-1 U,  S = C + U^T Z  (2 x 2).
        Eigen::MatrixXd& Rp = work.Rp;
        Rp.noalias() = Ar.transpose() * Ar;
        const Eigen::VectorXd av = Ar.transpose() * f;
        Rp.noalias() += f.squaredNorm() * d * d.transpose();
        const Eigen::MatrixXcd Ahb =
            real_times(Ar.transpose(), rhs) - kI * d.cast<cdouble>() * real_times(f.transpose(), rhs);
        const int r = static_cast<int>(q.cols());
        Eigen::MatrixXd &B = work.B, &X = work.X;
        B.resize(N, 2 + 2 * r);
        B.col(0) = av, B.col(1) = d;
        B.middleCols(2, r) = Ahb.real(), B.middleCols(2 + r, r) = Ahb.imag();
        const double pivots = real_cholesky_solve(Rp, B, X, work.cholesky);
        cond = pivots;  // ~ condition number of A (pivot ratio of Re(A^H A) = L L^T)
        // Not positive definite (extreme frequencies: omega^2 B/2g ~ 1e4, or ~1e-320): X is
        // not filled; cond = inf throws the NumericalError below.
        if (std::isfinite(pivots)) {
        Eigen::MatrixXcd Y(N, r);
        Y.real() = X.middleCols(2, r), Y.imag() = X.middleCols(2 + r, r);
        const Eigen::MatrixXd Z = X.leftCols(2);
        Eigen::Matrix2cd S;
        S << cdouble(0.0, 0.0), cdouble(0.0, 1.0), cdouble(0.0, -1.0), cdouble(0.0, 0.0);
        Eigen::Matrix2d UZ;
        UZ << av.dot(Z.col(0)), av.dot(Z.col(1)), d.dot(Z.col(0)), d.dot(Z.col(1));
        S += UZ.cast<cdouble>();
        Eigen::MatrixXcd UY(2, r);
        UY.row(0) = av.transpose().cast<cdouble>() * Y;
        UY.row(1) = d.transpose().cast<cdouble>() * Y;
        const Eigen::MatrixXcd solution = Y - Z.cast<cdouble>() * S.inverse() * UY;
        if (cond < 1e7) phi = solution;
        }
      }
      worst = std::max(worst, cond);
      if (!(cond < (M == 0 ? 1e15 : 1e7)))
        throw NumericalError(section_.name + ": singular close-fit system at omega = " + format_number(omega) +
                             " rad/s (condition estimate " + format_number(cond) + ")");
      m_plus.resize(q.cols());
      Eigen::MatrixXcd slope, curve;
      if (quadratic) shape_terms(s, phi, slope, curve);
      for (int r = 0; r < q.cols(); ++r) {
        cdouble acc = 0.0;
        for (int j = 0; j < N; ++j) {
          const cdouble n = to_complex(segments_.normals[j]);
          cdouble jp = phi(j, r) * Jp(j), jm = phi(j, r) * Jm(j);  // int phi e^{...} ds
          if (quadratic) {
            jp += slope(j, r) * Jp12(j, 0) + curve(j, r) * Jp12(j, 1);
            jm += slope(j, r) * Jm12(j, 0) + curve(j, r) * Jm12(j, 1);
          }
          acc += q(j, r) * Jp(j) - kI * nu * std::conj(n) * jp + sign * (q(j, r) * Jm(j) + kI * nu * n * jm);
          if (quadratic && s == 1 && r == 1) acc += roll_rate_(j) * (Jp12(j, 0) + sign * Jm12(j, 0));
        }
        m_plus(r) = acc / (2.0 * kPi);
      }
    } else {
      // Body rows: field normal velocity; lid rows: nu phi - 2 pi sigma_L = 0.
      const Eigen::VectorXd& w = single_factor[s];
      Eigen::MatrixXcd A(P, P);
      A.topRows(N) = layer_re[s].cast<cdouble>() + kI * (normal_factor[s] * w.transpose()).cast<cdouble>();
      if (M > 0) {
        A.bottomRows(M) = nu * (single_re[s].bottomRows(M).cast<cdouble>() +
                                kI * (f.tail(M) * w.transpose()).cast<cdouble>());
        for (int m = 0; m < M; ++m) A(N + m, N + m) -= 2.0 * kPi;
      }
      Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(P, q.cols());
      rhs.topRows(N) = q;
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
      const double rcond = lu.rcond();
      const double cond = rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
      worst = std::max(worst, cond);
      if (!(cond < 1e15))
        throw NumericalError(section_.name + ": singular Frank system at omega = " + format_number(omega) + " rad/s");
      const Eigen::MatrixXcd sigma = lu.solve(rhs);
      phi = single_re[s].topRows(N).cast<cdouble>().lazyProduct(sigma) +
            kI * f.head(N).cast<cdouble>() * (w.cast<cdouble>().transpose() * sigma);
      m_plus = (Jp + sign * Jm).transpose() * sigma;
      m_plus.transposeInPlace();
    }
  };
  Eigen::MatrixXcd phi_sym, phi_anti;
  Eigen::VectorXcd m_sym, m_anti;
  // Quadratic shape: the diffraction problem for the total potential. Green's identity for
  // phi_D in the fluid and for phi_I inside the body (G and phi_I both satisfy the free-surface
  // condition, so the interior waterline adds nothing) give, with dphi_T/dn = 0,
  //   pi phi_T(x) + int phi_T dG/dn ds = 2 pi phi_I(x)  at the body points,
  //        int phi_T dG/dn ds = 2 pi phi_I(x)            at the interior-waterline points
  // (the radiation equations' operator, derived in docs/frank.md). The right-hand side is then
  // exact where the scattered form's int G dphi_I/dn ds takes dphi_I/dn at the midpoints, a
  // 1/N^2 error the quadratic shape would keep. (M^+ of that column is not used.)
  Eigen::VectorXcd total_sym, total_anti;
  const bool total = quadratic && options_.diffraction;
  if (total) {
    total_sym.resize(P), total_anti.resize(P);
    for (int p = 0; p < P; ++p) {
      const double y = field_[p].real(), z = field_[p].imag();
      const double ez = std::exp(nu * z);
      total_sym(p) = 2.0 * kPi * kI * gw * ez * std::cos(nu * y);
      total_anti(p) = 2.0 * kPi * gw * ez * std::sin(nu * y);
    }
  }
  solve_problem(0, options_.diffraction ? q_sym : Eigen::MatrixXcd(q_sym.leftCols(1)), phi_sym, m_sym,
                total ? 1 : -1, total_sym);
  solve_problem(1, options_.diffraction ? q_anti : Eigen::MatrixXcd(q_anti.leftCols(2)), phi_anti, m_anti,
                total ? 2 : -1, total_anti);
  out.condition = worst;
  if (!phi_sym.allFinite() || !phi_anti.allFinite())
    throw NumericalError(section_.name + ": non-finite potential at omega = " + format_number(omega) + " rad/s");

  // Forces. Integrals over the whole contour = 2 x the right half (even integrands).
  Eigen::MatrixXcd psi(N, 3);
  psi.col(kSway) = phi_anti.col(0);
  psi.col(kHeave) = phi_sym.col(0);
  psi.col(kRoll) = phi_anti.col(1);
  Eigen::MatrixXd nk(N, 3);
  for (int i = 0; i < N; ++i) {
    const double y = mid[i].x(), z = mid[i].y();
    const double ny = segments_.normals[i].x(), nz = segments_.normals[i].y();
    const double L = segments_.lengths[i];
    nk(i, kSway) = 2.0 * L * ny;
    nk(i, kHeave) = 2.0 * L * nz;
    nk(i, kRoll) = 2.0 * L * (-(z - z0) * ny + y * nz);
  }
  // F_j = i omega rho int phi_k n_j ds with phi_k = i omega psi_k:  a = -rho Re Q, b = rho omega Im Q.
  // The integrals of the potential's shape: force_weights_ of the mode's symmetry.
  Eigen::Vector3cd m_plus;
  m_plus << m_anti(0), m_sym(0), m_anti(1);
  const Eigen::MatrixXcd W_sym = force_weights_[0].cast<cdouble>(), W_anti = force_weights_[1].cast<cdouble>();
  Eigen::Matrix3cd Q;
  Q.col(kSway) = W_anti * psi.col(kSway);
  Q.col(kHeave) = W_sym * psi.col(kHeave);
  Q.col(kRoll) = W_anti * psi.col(kRoll);
  detail::set_radiation_results(Q, m_plus, omega, env, out);

  // Exciting force on the fixed section: F_j = i omega rho int (phi_I + phi_D) n_j ds.
  const cdouble iwr = kI * omega * rho;
  out.froude_krylov(kHeave) = iwr * nk.col(kHeave).cast<cdouble>().dot(phi_inc_sym);
  out.froude_krylov(kSway) = iwr * nk.col(kSway).cast<cdouble>().dot(phi_inc_anti);
  out.froude_krylov(kRoll) = iwr * nk.col(kRoll).cast<cdouble>().dot(phi_inc_anti);
  // Quadratic shape: phi_I integrated exactly over each segment, e^{nu z -/+ i nu y} =
  // e^{-i nu c}, e^{i nu conj c} (the Froude-Krylov force as exact as the radiation forces).
  Eigen::VectorXcd inc_sym_integral, inc_anti_integral;
  if (quadratic) {
    inc_sym_integral = kI * gw * 0.5 * (Jm.head(N) + Jp.head(N));
    inc_anti_integral = gw * (Jp.head(N) - Jm.head(N)) / (2.0 * kI);
    Eigen::Vector3cd fk = Eigen::Vector3cd::Zero();
    for (int i = 0; i < N; ++i) {
      const double ny = segments_.normals[i].x(), nz = segments_.normals[i].y();
      const double n4 = -(mid[i].y() - z0) * ny + mid[i].x() * nz;
      const cdouble anti1 = gw * (Jp12(i, 0) - Jm12(i, 0)) / (2.0 * kI);
      fk(kHeave) += 2.0 * nz * inc_sym_integral(i);
      fk(kSway) += 2.0 * ny * inc_anti_integral(i);
      fk(kRoll) += 2.0 * (n4 * inc_anti_integral(i) + roll_rate_(i) * anti1);
    }
    out.froude_krylov = iwr * fk;
  }
  // The diffraction column as solved: phi_D, or phi_T for the total form (zero without it).
  Eigen::VectorXcd phi_d_sym = Eigen::VectorXcd::Zero(N), phi_d_anti = Eigen::VectorXcd::Zero(N);
  if (options_.diffraction) {
    phi_d_sym = phi_sym.col(1);
    phi_d_anti = phi_anti.col(2);
    Eigen::Vector3cd f;
    f(kHeave) = iwr * W_sym.row(kHeave).transpose().dot(phi_d_sym);
    f(kSway) = iwr * W_anti.row(kSway).transpose().dot(phi_d_anti);
    f(kRoll) = iwr * W_anti.row(kRoll).transpose().dot(phi_d_anti);
    // The total potential's forces are the exciting force, the diffraction part what the
    // Froude-Krylov force (exact on the segments) leaves.
    out.exciting = total ? f : out.froude_krylov + f;
    out.diffraction = total ? f - out.froude_krylov : f;
  } else {
    out.exciting = out.haskind;
    out.diffraction = out.haskind - out.froude_krylov;
  }
  auto finite = [](const auto& m) { return m.allFinite(); };
  if (!finite(out.added_mass) || !finite(out.damping) || !finite(out.exciting) || !finite(out.haskind))
    throw NumericalError(section_.name + ": non-finite close-fit result at omega = " + format_number(omega) + " rad/s");
  if (potentials) {
    potentials->omega = omega;
    potentials->radiation_slope = Eigen::MatrixX3cd::Zero(N, 3);
    if (quadratic) {  // segment means of the quadratic: phi_j + b_j L_j^2 / 12, and its slope a_j
      Eigen::MatrixXcd slope, curve;
      Eigen::MatrixXcd anti(N, 3), sym(N, 2);
      anti << psi.col(kSway), psi.col(kRoll), phi_d_anti;
      sym << psi.col(kHeave), phi_d_sym;
      shape_terms(1, anti, slope, curve);
      potentials->radiation_slope.col(kSway) = slope.col(0), potentials->radiation_slope.col(kRoll) = slope.col(1);
      for (int i = 0; i < N; ++i) anti.row(i) += curve.row(i) * (segments_.lengths[i] * segments_.lengths[i] / 12.0);
      shape_terms(0, sym, slope, curve);
      potentials->radiation_slope.col(kHeave) = slope.col(0);
      for (int i = 0; i < N; ++i) sym.row(i) += curve.row(i) * (segments_.lengths[i] * segments_.lengths[i] / 12.0);
      psi.col(kSway) = anti.col(0), psi.col(kRoll) = anti.col(1), psi.col(kHeave) = sym.col(0);
      phi_d_anti = anti.col(2), phi_d_sym = sym.col(1);
      if (total)  // phi_D = phi_T - phi_I, phi_I's segment means exact (the Froude-Krylov integrals)
        for (int i = 0; i < N; ++i) {
          phi_d_sym(i) -= inc_sym_integral(i) / segments_.lengths[i];
          phi_d_anti(i) -= inc_anti_integral(i) / segments_.lengths[i];
        }
    }
    potentials->radiation = psi;
    potentials->diffraction.resize(N, 2);
    potentials->diffraction.col(0) = phi_d_sym + phi_d_anti;
    potentials->diffraction.col(1) = phi_d_sym - phi_d_anti;
  }
  return out;
}

SectionHydrodynamics FrankSolver::infinite_frequency(const Environment& env) const {
  env.validate();
  SectionHydrodynamics out;
  out.omega = out.wave_number = std::numeric_limits<double>::infinity();
  if (section_.kind == SectionKind::degenerate) return out;
  const int N = segments_.size();
  const double z0 = options_.roll_axis_z;
  // pi phi + int phi dG/dn ds = int G q ds with the Rankine parts only (the body rows; the
  // interior-waterline rows vanish identically since r1 = r2 on z = 0). Potential form for
  // both formulations: the rigid-lid-free (phi = 0) interior problem has no eigenvalues.
  Eigen::MatrixXd q_sym(N, 1), q_anti(N, 2);
  for (int i = 0; i < N; ++i) {
    const double y = segments_.midpoints[i].x(), z = segments_.midpoints[i].y();
    const double ny = segments_.normals[i].x(), nz = segments_.normals[i].y();
    q_sym(i, 0) = nz;
    q_anti(i, 0) = ny;
    q_anti(i, 1) = -(z - z0) * ny + y * nz;
  }
  Eigen::MatrixXd phi_sym, phi_anti;
  double worst = 1.0;
  for (int s = 0; s < 2; ++s) {
    Eigen::MatrixXd A = rankine_double_[s].topRows(N);
    for (int i = 0; i < N; ++i) A(i, i) += kPi;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    const double rcond = lu.rcond();
    worst = std::max(worst, rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity());
    if (!(rcond > 1e-15)) throw NumericalError(section_.name + ": singular infinite-frequency system");
    Eigen::MatrixXd rhs = rankine_single_[s].topRows(N) * (s == 0 ? q_sym : q_anti);
    if (s == 1 && rankine_roll_rate_.size() > 0) rhs.col(1) += rankine_roll_rate_.head(N);  // quadratic shape
    (s == 0 ? phi_sym : phi_anti) = lu.solve(rhs);
  }
  Eigen::MatrixXd psi(N, 3);
  psi.col(kSway) = phi_anti.col(0), psi.col(kHeave) = phi_sym.col(0), psi.col(kRoll) = phi_anti.col(1);
  Eigen::Matrix3d Q;
  Q.col(kSway) = force_weights_[1] * psi.col(kSway);
  Q.col(kHeave) = force_weights_[0] * psi.col(kHeave);
  Q.col(kRoll) = force_weights_[1] * psi.col(kRoll);
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) out.added_mass(j, k) = ((j == kHeave) == (k == kHeave)) ? -env.rho * Q(j, k) : 0.0;
  out.condition = worst;
  return out;
}

SectionResult FrankSolver::solve(const std::vector<double>& omegas, const Environment& env) const {
  SectionResult result;
  result.section = section_;
  result.properties = properties_;
  result.segments = segments_;
  result.roll_axis_z = options_.roll_axis_z;
  SolverSummary& sum = result.summary;
  for (const std::string& n : section_.notes) sum.notes.push_back(n);
  const bool source = options_.formulation == Formulation::source;
  {
    std::ostringstream m;
    m << "close-fit (Frank 1967), ";
    if (source)
      m << "source strengths";
    else if (quadratic_)
      m << "potential (Green's identity), quadratic on each segment"
        << (options_.shape == PotentialShape::automatic ? " (automatic: the contour has a straight piece)" : "");
    else
      m << "potential (Green's identity), constant on each segment"
        << (options_.shape == PotentialShape::automatic ? " (automatic: no straight piece)" : "");
    m << " on " << segments_.size() << " segments of the half contour ("
      << (options_.spacing == Spacing::cosine ? "cosine" : "uniform") << " spacing, "
      << segments_.corners.size() << " corners kept)";
    sum.method = m.str();
  }
  if (section_.kind == SectionKind::degenerate) {
    sum.status = SolverSummary::Status::degenerate;
    sum.method = "none (degenerate section)";
    sum.notes.push_back(section_.name + ": degenerate section (no immersed area): every coefficient is 0");
  } else if (section_.kind == SectionKind::submerged) {
    sum.irregular_frequencies = "none: a fully submerged section has no interior free surface";
  } else if (lid_count_ > 0) {
    sum.irregular_frequencies =
        source ? "removed: " + std::to_string(lid_count_) +
                     " source segments on the interior half waterline, zero vertical velocity under them"
               : "removed: Green's identity = 0 at " + std::to_string(lid_count_) +
                     " points of the interior half waterline, least squares (normal equations, Cholesky)";
  } else {
    sum.irregular_frequencies =
        "NOT removed (irregular_fix = none): results are wrong near the interior eigenfrequencies "
        "(semicircle: omega^2 R/g = 1.8 heave, 3.25 sway)";
  }
  double worst_resolution = std::numeric_limits<double>::infinity();
  double max_length = 0.0;
  for (double L : segments_.lengths) max_length = std::max(max_length, L);
  Workspace work;
  for (double omega : omegas) {
    SectionPotentials pot;
    result.frequencies.push_back(solve(omega, env, options_.potentials ? &pot : nullptr, work));
    if (options_.potentials) result.potentials.push_back(std::move(pot));
    sum.worst_condition = std::max(sum.worst_condition, result.frequencies.back().condition);
    if (max_length > 0.0)
      worst_resolution = std::min(worst_resolution, 2.0 * kPi * env.g / (omega * omega) / max_length);
  }
  if (worst_resolution < 10.0)
    sum.warnings.push_back("the longest segment is 1/" + format_number(std::round(worst_resolution * 10) / 10) +
                           " of the shortest wavelength: use at least 10 segments per wavelength (more segments)");
  if (sum.worst_condition > 1e8)
    sum.warnings.push_back("ill-conditioned system (condition estimate " + format_number(sum.worst_condition) +
                           " > 1e8): a frequency is close to an irregular frequency");
  if (sum.status == SolverSummary::Status::ok && !sum.warnings.empty()) sum.status = SolverSummary::Status::warning;
  return result;
}

SectionResult solve_frank(const Section& section, const std::vector<double>& omegas, const FrankOptions& options,
                          const Environment& env) {
  return FrankSolver(section, options).solve(omegas, env);
}

}  // namespace seakeep::strip
