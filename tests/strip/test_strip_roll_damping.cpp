// Viscous roll damping (roll_damping.hpp): Ikeda's components and their laws (friction
// independent of the amplitude and ~ sqrt(omega); eddy and bilge keels ~ omega phi_a times
// their drag coefficients; lift ~ U), and a box hull with bilge keels in beam seas whose roll
// peak is finite and lower than the inviscid one, with the components reported.
#include "seakeep/strip/roll_damping.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "seakeep/common/errors.hpp"
#include "seakeep/offsets/case.hpp"
#include "seakeep/strip/strip_theory.hpp"

using namespace seakeep;
using namespace seakeep::strip;

namespace {

constexpr double kPi = std::numbers::pi;

// A conventional ship-like hull description (S-175-like proportions, model scale 1:50).
RollDampingHull ship() {
  RollDampingHull h;
  h.length = 3.5;
  h.beam = 0.508;
  h.draft = 0.19;
  h.block_coefficient = 0.57;
  h.midship_coefficient = 0.97;
  h.wetted_surface = 2.1;
  h.cog_z = 0.0;
  h.rho = 1000.0;
  h.kinematic_viscosity = 1.14e-6;
  for (int i = 0; i <= 20; ++i) {
    const double x = -1.75 + 0.175 * i, xi = x / 1.75;
    const double b = h.beam * std::sqrt(std::max(0.0, 1.0 - std::pow(xi, 4)));
    h.sections.push_back({x, b, h.draft, 0.9 * b * h.draft});
  }
  return h;
}

std::string box_case(const std::string& strip) {
  return R"([hull]
builtin = "box"
length = 100.0
beam = 20.0
depth = 12.0
draft = 6.0

[mass]
kg = 7.0
kxx = 7.0

[conditions]
speed_m_s = [0.0]
headings_deg = [90.0]
omega_rad_s = [0.30, 0.34, 0.38, 0.40, 0.42, 0.44, 0.46, 0.48, 0.50, 0.52, 0.54, 0.56, 0.58, 0.60, 0.62, 0.64, 0.66, 0.70, 0.75, 0.80, 0.90, 1.0]
)" + strip;
}

double roll_peak(const StripResult& r, double* at = nullptr) {
  double peak = 0.0;
  for (const MotionResponse& m : r.results.motions)
    if (std::abs(m.motion(3)) > peak) {
      peak = std::abs(m.motion(3));
      if (at) *at = m.omega_e;
    }
  return peak;
}

StripResult run(const std::string& text) {
  const offsets::Case c = offsets::read_case_string(text);
  return solve_strip(c, strip_options_from_case(c.table));
}

}  // namespace

TEST(IkedaRollDamping, ComponentLaws) {
  RollDampingHull h = ship();
  const double w = 5.0, phi = 0.1;
  const RollDampingComponents c = ikeda_roll_damping(h, w, 0.0, phi);
  EXPECT_GT(c.friction, 0.0);
  EXPECT_GT(c.eddy, 0.0);
  EXPECT_EQ(c.lift, 0.0);  // no lift at zero speed
  EXPECT_EQ(c.bilge_keel_normal, 0.0);
  // Friction (Kato, laminar): independent of phi_a, proportional to sqrt(omega).
  EXPECT_NEAR(ikeda_roll_damping(h, w, 0.0, 2 * phi).friction, c.friction, 1e-12 * c.friction);
  EXPECT_NEAR(ikeda_roll_damping(h, 4 * w, 0.0, phi).friction, 2.0 * c.friction, 1e-12 * c.friction);
  // Eddy: 4/(3 pi) rho d^4 omega phi_a C_R with C_R independent of both.
  EXPECT_NEAR(ikeda_roll_damping(h, 2 * w, 0.0, phi).eddy, 2.0 * c.eddy, 1e-12 * c.eddy);
  EXPECT_NEAR(ikeda_roll_damping(h, w, 0.0, 3 * phi).eddy, 3.0 * c.eddy, 1e-12 * c.eddy);
  // Speed: eddy reduced by (0.04 K)^2/(1 + (0.04 K)^2), K = omega L/U; lift linear in U.
  const double U = 1.0, k = 0.04 * w * h.length / U;
  const RollDampingComponents s = ikeda_roll_damping(h, w, U, phi);
  EXPECT_NEAR(s.eddy, c.eddy * k * k / (1 + k * k), 1e-12 * c.eddy);
  EXPECT_GT(s.lift, 0.0);
  EXPECT_NEAR(ikeda_roll_damping(h, w, 2 * U, phi).lift, 2.0 * s.lift, 1e-12 * s.lift);
  EXPECT_NEAR(s.friction, c.friction * (1.0 + 4.1 * U / (w * h.length)), 1e-12 * c.friction);
  // A vanishing speed tends to the zero-speed values (K = omega L/U overflowed to inf below
  // U ~ 1e-154 m/s, and the speed factor inf/inf was NaN).
  for (double tiny : {1e-160, 1e-300}) {
    const RollDampingComponents t = ikeda_roll_damping(h, w, tiny, phi);
    EXPECT_NEAR(t.eddy, c.eddy, 1e-12 * c.eddy) << tiny;
    EXPECT_NEAR(t.total(), c.total(), 1e-12 * c.total()) << tiny;
  }
  // Bilge keels: linear in their length; more with a higher keel; C_D from Keulegan-Carpenter.
  h.bilge_keel = BilgeKeel{1.0, 0.01};
  const RollDampingComponents b1 = ikeda_roll_damping(h, w, 0.0, phi);
  h.bilge_keel = BilgeKeel{2.0, 0.01};
  const RollDampingComponents b2 = ikeda_roll_damping(h, w, 0.0, phi);
  h.bilge_keel = BilgeKeel{1.0, 0.02};
  const RollDampingComponents b3 = ikeda_roll_damping(h, w, 0.0, phi);
  EXPECT_GT(b1.bilge_keel_normal, 0.0);
  EXPECT_GT(b1.bilge_keel_hull, 0.0);
  EXPECT_NEAR(b2.bilge_keel_normal, 2.0 * b1.bilge_keel_normal, 1e-12 * b1.bilge_keel_normal);
  EXPECT_NEAR(b2.bilge_keel_hull, 2.0 * b1.bilge_keel_hull, 1e-12 * b1.bilge_keel_hull);
  EXPECT_GT(b3.bilge_keel_normal, b1.bilge_keel_normal);
  EXPECT_GT(b3.total(), b1.total());
  std::printf("S-175-like model at omega %.1f rad/s, phi_a %.2f rad: B_F %.4g, B_E %.4g, B_BKN %.4g, B_BKH %.4g N m s\n", w,
              phi, b1.friction, b1.eddy, b1.bilge_keel_normal, b1.bilge_keel_hull);
}

TEST(IkedaRollDamping, RejectsBadInput) {
  RollDampingHull h = ship();
  EXPECT_THROW(ikeda_roll_damping(h, -1.0, 0.0, 0.1), InputError);
  EXPECT_THROW(ikeda_roll_damping(h, 1.0, 0.0, 0.0), InputError);
  h.draft = 0.0;
  EXPECT_THROW(ikeda_roll_damping(h, 1.0, 0.0, 0.1), InputError);
  h = ship();
  h.bilge_keel = BilgeKeel{1.0, -0.1};
  EXPECT_THROW(ikeda_roll_damping(h, 1.0, 0.0, 0.1), InputError);
}

TEST(IkedaRollDamping, BoxWithBilgeKeelsHasAFiniteRollPeak) {
  const StripResult inviscid = run(box_case("[strip]\nroll_damping = \"none\"\n"));
  const StripResult naked = run(box_case("[strip]\nroll_damping = \"ikeda\"\n"));
  const StripResult keels = run(box_case("[strip]\nroll_damping = \"ikeda\"\nbilge_keel = { length = 50.0, height = 0.5 }\n"));
  const StripResult fraction = run(box_case("[strip]\nroll_damping_fraction = 0.05\n"));
  double w_peak = 0.0;
  const double p_inviscid = roll_peak(inviscid, &w_peak), p_naked = roll_peak(naked), p_keels = roll_peak(keels),
               p_fraction = roll_peak(fraction);
  std::printf("box 100 x 20 x 6 m, GM 1.56 m, beam seas: roll peak (rad/m) inviscid %.3f at %.2f rad/s, Ikeda naked %.3f, "
              "Ikeda with bilge keels %.3f, 5%% of critical %.3f\n",
              p_inviscid, w_peak, p_naked, p_keels, p_fraction);
  EXPECT_TRUE(std::isfinite(p_keels));
  EXPECT_GT(p_inviscid, 1.2 * p_naked);
  EXPECT_GT(p_naked, 1.1 * p_keels);
  // Components reported at every frequency; at the peak the viscous part is a few % of critical.
  ASSERT_EQ(keels.roll_damping.size(), keels.results.radiation.size());
  for (const RollDampingRecord& d : keels.roll_damping) {
    EXPECT_GT(d.components.friction, 0.0);
    EXPECT_GT(d.components.eddy, 0.0);
    EXPECT_GT(d.components.bilge_keel_normal, 0.0);
    EXPECT_GT(d.components.bilge_keel_hull, 0.0);
    EXPECT_EQ(d.components.lift, 0.0);
    EXPECT_NEAR(d.viscous, d.components.total(), 1e-12 * d.viscous);
    EXPECT_GT(d.critical, 0.0);
    if (std::abs(d.omega_e - w_peak) < 0.03) {
      std::printf("  at %.2f rad/s: wave %.4g, friction %.4g, eddy %.4g, BK normal %.4g, BK hull %.4g N m s/rad; "
                  "viscous/critical %.3f, wave/critical %.3f\n",
                  d.omega_e, d.wave, d.components.friction, d.components.eddy, d.components.bilge_keel_normal,
                  d.components.bilge_keel_hull, d.viscous / d.critical, d.wave / d.critical);
      EXPECT_GT(d.viscous / d.critical, 0.01);
      EXPECT_LT(d.viscous / d.critical, 0.5);
    }
  }
  for (const RollDampingRecord& d : fraction.roll_damping) EXPECT_NEAR(d.viscous / d.critical, 0.05, 1e-12);
  // The output file lists every component.
  const auto dir = std::filesystem::path(SEAKEEP_TEST_OUTPUT_DIR) / "roll_damping";
  write_roll_damping_csv(dir / "roll_damping.csv", keels);
  EXPECT_GT(std::filesystem::file_size(dir / "roll_damping.csv"), 500u);
}
