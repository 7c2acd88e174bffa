// The panel solver (panel3d/solver.hpp) in the two exact limits of the free-surface
// condition, where no wave Green function is needed, and the Rankine panel integrals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seakeep/offsets/hull.hpp"
#include "seakeep/panel3d/mesh.hpp"
#include "seakeep/panel3d/rankine.hpp"
#include "seakeep/panel3d/solver.hpp"

#include "free_surface_limits.hpp"

using namespace seakeep;
using namespace seakeep::panel3d;
using namespace seakeep::panel3d::testing;

namespace {

constexpr double kPi = std::numbers::pi;

// Brute-force integrals over a panel by a fine midpoint rule on its bilinear map.
RankineIntegrals brute(const Panel& p, const Vector3d& x, int n = 400) {
  RankineIntegrals r;
  const auto& v = p.vertices;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double s = (a + 0.5) / n, t = (b + 0.5) / n;
      const Vector3d q = (1 - s) * (1 - t) * v[0] + s * (1 - t) * v[1] + s * t * v[2] + (1 - s) * t * v[3];
      const Vector3d ds = (1 - t) * (v[1] - v[0]) + t * (v[2] - v[3]);
      const Vector3d dt = (1 - s) * (v[3] - v[0]) + s * (v[2] - v[1]);
      const double w = ds.cross(dt).norm() / (n * n);
      const Vector3d d = x - q;
      r.source += w / d.norm();
      r.dipole += w * d.dot(p.normal) / std::pow(d.norm(), 3);
    }
  return r;
}

}  // namespace

TEST(Rankine, ExactIntegralsAgreeWithQuadrature) {
  const Panel p = make_panel({Vector3d(0, 0, 0), Vector3d(1.0, 0.1, 0), Vector3d(1.2, 0.9, 0), Vector3d(-0.1, 1.0, 0)});
  for (const Vector3d& x : {Vector3d(0.5, 0.5, 0.3), Vector3d(0.3, -0.4, -0.2), Vector3d(2.0, 1.5, 0.7),
                            Vector3d(0.5, 0.5, 0.1)}) {
    const RankineIntegrals e = rankine_exact(p, x), b = brute(p, x);
    EXPECT_NEAR(e.source, b.source, 2e-4 * std::abs(b.source)) << x.transpose();
    EXPECT_NEAR(e.dipole, b.dipole, 2e-3 * std::abs(b.dipole) + 1e-4) << x.transpose();
  }
  // Solid angle jumps by 4 pi through the panel; the self term of the source is finite.
  const RankineIntegrals above = rankine_exact(p, p.centroid + 1e-9 * p.normal);
  const RankineIntegrals below = rankine_exact(p, p.centroid - 1e-9 * p.normal);
  EXPECT_NEAR(above.dipole - below.dipole, 4 * kPi, 1e-6);
  const RankineIntegrals self = rankine_exact(p, p.centroid, true);
  EXPECT_EQ(self.dipole, 0.0);
  EXPECT_NEAR(self.source, brute(p, p.centroid, 2000).source, 2e-3 * self.source);
  // Far field: one-point rule within (radius/R)^2.
  const Vector3d far(10, 8, 5);
  EXPECT_NEAR(rankine_far(p, far).source, rankine_exact(p, far).source, 1e-3 * rankine_exact(p, far).source);
}

// Hemisphere added mass in the limits, normalised by 2/3 pi rho a^3:
//   heave K -> inf: 0.5 exactly (sphere in unbounded fluid); K -> 0: 0.83095 (Legendre series,
//   scripts/hemisphere_limits.py; Hulme 1982 Table 1 ka = 0: 0.8310);
//   surge K -> 0: 0.5 exactly; K -> inf: 0.2732 (Hulme's ka -> inf entry; the series gives
//   0.27294 at 40 terms, converging slowly upward).
TEST(Solver, HemisphereAddedMassInTheLimits) {
  const double mass = 2.0 / 3.0 * kPi * 1000.0;
  struct Case {
    FreeSurface f;
    double heave, surge;
  } cases[] = {{FreeSurface::infinite_frequency, 0.5, 0.2732}, {FreeSurface::rigid_lid, 0.83095, 0.5}};
  for (const Case& c : cases) {
    for (int n : {8, 12, 16}) {
      const Mesh mesh = hemisphere_mesh(1.0, n, 4 * n);
      const FrequencySolution s = solve_one(mesh, limit(c.f));
      const double a33 = s.added_mass(2, 2) / mass, a11 = s.added_mass(0, 0) / mass;
      std::printf("%s, %zu panels: A33 %.4f (%.4f), A11 %.4f (%.4f), A22 %.4f, B33 %.2e\n",
                  c.f == FreeSurface::rigid_lid ? "K->0" : "K->inf", mesh.full_count(), a33, c.heave, a11, c.surge,
                  s.added_mass(1, 1) / mass, s.damping(2, 2));
      if (n == 16) {
        EXPECT_NEAR(a33, c.heave, 0.01 * c.heave);
        EXPECT_NEAR(a11, c.surge, 0.01 * c.surge);
      }
      EXPECT_NEAR(s.added_mass(1, 1), s.added_mass(0, 0), 1e-6 * s.added_mass(0, 0));  // axisymmetric
      EXPECT_NEAR(s.damping(2, 2), 0.0, 1e-9 * mass);
    }
  }
}

TEST(Solver, SymmetryClassesGiveTheFullSolution) {
  // The same hemisphere with two symmetry planes, one, and none: identical coefficients.
  const Mesh quarter = hemisphere_mesh(1.0, 6, 24, true, false);
  Mesh half = quarter;
  half.panels = quarter.full_panels();
  std::vector<Panel> port;
  for (const Panel& p : half.panels)
    if (p.centroid.y() > 0) port.push_back(p);
  half.panels = port;
  half.symmetric_x = false;
  Mesh full = quarter;
  full.panels = quarter.full_panels();
  full.symmetric_x = full.symmetric_y = false;
  const PanelOptions o = limit(FreeSurface::rigid_lid);
  const FrequencySolution a = solve_one(quarter, o), b = solve_one(half, o), c = solve_one(full, o);
  const double scale = a.added_mass(2, 2);
  EXPECT_LT((a.added_mass - b.added_mass).cwiseAbs().maxCoeff(), 1e-9 * scale);
  EXPECT_LT((a.added_mass - c.added_mass).cwiseAbs().maxCoeff(), 1e-9 * scale);
  // Symmetric added mass (Green's theorem) and the zero couplings of a symmetric body.
  const Matrix6d& A = c.added_mass;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR(A(i, j), A(j, i), 1e-2 * std::sqrt(std::abs(A(i, i) * A(j, j))) + 1e-9 * scale) << i << j;
}

// The potentials handed out (keep_potentials) are row for row those of mesh.full_panels():
// a box (both symmetry planes, so pitch and surge-pitch are not zero) against the same
// panels solved without symmetry, and the force integral over full_panels() against the
// solver's own A. (The rows once came in the solver's image order, y-mirror before x-mirror:
// the pitch potential summed over full_panels() gave A55 = 0.)
// A 4 x 1 x 0.5 m box meshed at `target` panels with both symmetry planes (its stored
// quarter), and the same panels (and lid) written out whole, without symmetry.
namespace {
struct QuarterAndFull {
  Mesh quarter, full;
};
QuarterAndFull box_quarter_and_full(int target, bool lid) {
  MeshOptions mo;
  mo.target_panels = target;
  mo.lid = lid;
  QuarterAndFull b{mesh_hull(offsets::box_barge(4.0, 1.0, 0.5, 1.0), mo), {}};
  EXPECT_TRUE(b.quarter.symmetric_x && b.quarter.symmetric_y);
  b.full = b.quarter;
  b.full.panels = b.quarter.full_panels();
  b.full.lid = b.quarter.full_lid();
  b.full.symmetric_x = b.full.symmetric_y = false;
  return b;
}
}  // namespace

TEST(Solver, HandedOutPotentialsFollowFullPanels) {
  const auto [quarter, full] = box_quarter_and_full(200, false);
  PanelOptions o = limit(FreeSurface::waves);
  o.keep_potentials = true;
  const FrequencySolution a = solve_one(quarter, o, 3.0), b = solve_one(full, o, 3.0);
  const std::vector<Panel> panels = quarter.full_panels();
  ASSERT_EQ(a.radiation_potential.rows(), static_cast<Eigen::Index>(panels.size()));
  ASSERT_EQ(b.radiation_potential.rows(), static_cast<Eigen::Index>(panels.size()));
  const double phi_scale = b.radiation_potential.cwiseAbs().maxCoeff();
  EXPECT_LT((a.radiation_potential - b.radiation_potential).cwiseAbs().maxCoeff(), 1e-8 * phi_scale);
  EXPECT_LT((a.diffraction_potential - b.diffraction_potential).cwiseAbs().maxCoeff(),
            1e-8 * b.diffraction_potential.cwiseAbs().maxCoeff());
  // A_ij = -rho Re int phi_j n_i dS over full_panels(), n_4..6 = r x n about the origin.
  const double rho = kLimitEnv.rho;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      cdouble f = 0.0;
      for (std::size_t k = 0; k < panels.size(); ++k) {
        const Panel& p = panels[k];
        const Vector3d m = p.centroid.cross(p.normal);
        const double n_i = i < 3 ? p.normal(i) : m(i - 3);
        f += -rho * a.radiation_potential(static_cast<Eigen::Index>(k), j) * n_i * p.area;
      }
      const double scale = std::sqrt(std::abs(a.added_mass(i, i) * a.added_mass(j, j)));
      EXPECT_NEAR(f.real(), a.added_mass(i, j), 1e-9 * scale + 1e-12) << i << j;
    }
  EXPECT_GT(a.added_mass(4, 4), 0.0);
}

// The assembly without symmetry has a direct path for the source columns with no pair near a
// free-surface image, in chunks of 256 sources, for body and lid rows. Against the same body
// solved with its two symmetry planes (the general path, by parity classes): 712 body panels
// (several chunks, a partial last block of 64 rows) and their lid rows, one frequency with
// waves. The same discretisation, so the coefficients and forces agree to the solves' rounding.
TEST(Solver, FullAssemblyWithLidAgreesWithSymmetry) {
  const auto [quarter, full] = box_quarter_and_full(700, true);
  ASSERT_FALSE(quarter.lid.empty());
  ASSERT_GT(full.panels.size(), 2u * 256u);  // three chunks of sources, the last partial
  ASSERT_NE(full.panels.size() % 64, 0u);    // a partial last block of rows
  const PanelOptions o = limit(FreeSurface::waves, true);
  const FrequencySolution a = solve_one(quarter, o, 4.0), b = solve_one(full, o, 4.0);
  const double scale_a = a.added_mass.diagonal().head<3>().cwiseAbs().maxCoeff();
  const double scale_b = a.damping.diagonal().head<3>().cwiseAbs().maxCoeff();
  std::printf("box 4 x 1 x 0.5 m, %zu body + %zu lid panels, omega = 4 rad/s: max |A - A_sym| %.2e, |B - B_sym| %.2e "
              "(of %.3g, %.3g)\n", full.panels.size(), full.lid.size(), (a.added_mass - b.added_mass).cwiseAbs().maxCoeff(),
              (a.damping - b.damping).cwiseAbs().maxCoeff(), scale_a, scale_b);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double sa = std::sqrt(std::abs(a.added_mass(i, i) * a.added_mass(j, j))) + 1e-12 * scale_a;
      const double sb = std::sqrt(std::abs(a.damping(i, i) * a.damping(j, j))) + 1e-12 * scale_b;
      EXPECT_NEAR(a.added_mass(i, j), b.added_mass(i, j), 1e-8 * sa) << i << j;
      EXPECT_NEAR(a.damping(i, j), b.damping(i, j), 1e-8 * sb) << i << j;
    }
  ASSERT_EQ(a.waves.size(), 1u);
  ASSERT_EQ(b.waves.size(), 1u);
  const double f_scale = a.waves[0].diffraction.cwiseAbs().maxCoeff();
  EXPECT_LT((a.waves[0].diffraction - b.waves[0].diffraction).cwiseAbs().maxCoeff(), 1e-8 * f_scale);
  EXPECT_LT((a.kochin_damping - b.kochin_damping).cwiseAbs().maxCoeff(), 1e-8 * a.kochin_damping.cwiseAbs().maxCoeff());
}

// solver = "eigen" (use_lapack false) runs without OpenBLAS, the wave-part products included,
// and gives the LAPACK path's results to rounding (no symmetry, waves, with the lid).
TEST(Solver, EigenAndLapackPathsAgree) {
  const Mesh quarter = hemisphere_mesh(1.0, 6, 24, true, false);
  Mesh full = quarter;
  full.panels = quarter.full_panels();
  full.symmetric_x = full.symmetric_y = false;
  PanelOptions o = limit(FreeSurface::waves);
  o.threads = 1;
  const FrequencySolution a = solve_one(full, o, 2.0);
  o.use_lapack = false;
  const FrequencySolution b = solve_one(full, o, 2.0);
  const double scale = a.added_mass(2, 2);
  EXPECT_LT((a.added_mass - b.added_mass).cwiseAbs().maxCoeff(), 1e-9 * scale);
  EXPECT_LT((a.damping - b.damping).cwiseAbs().maxCoeff(), 1e-9 * scale);
  ASSERT_EQ(a.waves.size(), 1u);
  const double f = a.waves[0].froude_krylov.cwiseAbs().maxCoeff();
  EXPECT_LT((a.waves[0].diffraction - b.waves[0].diffraction).cwiseAbs().maxCoeff(), 1e-9 * f);
}

// The speed corrections of STF (1970) satisfy the Timman-Newman (1962) relations
// A_ij(U) = A_ji(-U), B_ij(U) = B_ji(-U) for a zero-speed symmetric A0, B0, and vanish at U = 0.
TEST(Solver, SpeedCorrectionsSatisfyTimmanNewman) {
  Matrix6d A0 = Matrix6d::Zero(), B0 = Matrix6d::Zero();
  A0.diagonal() << 10, 20, 30, 4, 50, 60;
  B0.diagonal() << 1, 2, 3, 0.4, 5, 6;
  A0(2, 4) = A0(4, 2) = -3.0;
  B0(2, 4) = B0(4, 2) = -0.7;
  A0(1, 5) = A0(5, 1) = 2.5;
  B0(1, 5) = B0(5, 1) = 0.6;
  A0(1, 3) = A0(3, 1) = 1.5;
  B0(1, 3) = B0(3, 1) = 0.2;
  const double w = 0.8;
  Matrix6d Ap = A0, Bp = B0, Am = A0, Bm = B0, Az = A0, Bz = B0;
  apply_speed_corrections(Ap, Bp, 2.0, w);
  apply_speed_corrections(Am, Bm, -2.0, w);
  apply_speed_corrections(Az, Bz, 0.0, w);
  EXPECT_EQ(Az, A0);
  EXPECT_EQ(Bz, B0);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(Ap(i, j), Am(j, i), 1e-12) << i << j;
      EXPECT_NEAR(Bp(i, j), Bm(j, i), 1e-12) << i << j;
    }
  // STF eqs. 9, 10 and 13 (no transom terms): heave-pitch coupling from the zero-speed heave
  // coefficients.
  EXPECT_NEAR(Ap(2, 4), -3.0 - 2.0 / (w * w) * 3.0, 1e-12);
  EXPECT_NEAR(Bp(2, 4), -0.7 + 2.0 * 30.0, 1e-12);
  EXPECT_NEAR(Ap(4, 4), 50.0 + 4.0 / (w * w) * 30.0, 1e-12);
}
