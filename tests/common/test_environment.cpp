#include "seakeep/common/environment.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "seakeep/common/waves.hpp"

using namespace seakeep;

TEST(Environment, DeepWaterDispersion) {
  Environment env;
  EXPECT_TRUE(env.deep_water());
  EXPECT_DOUBLE_EQ(wave_number(2.0, env), 4.0 / 9.81);
  // seed eq. 4.1: lambda/L = 1 for L = 200 m at omega = 0.55505 rad/s (5 digits printed; the
  // seed's g was about 9.806, hence 4e-4)
  EXPECT_NEAR(wavelength(0.55505, env) / 200.0, 1.0, 4e-4);
  EXPECT_NEAR(wave_frequency(wave_number(1.3, env), env), 1.3, 1e-14);
}

TEST(Environment, FiniteDepthDispersionIsSolved) {
  Environment env;
  for (double h : {0.5, 5.0, 50.0, 500.0}) {
    env.depth = h;
    for (double omega : {0.05, 0.3, 1.0, 3.0, 10.0}) {
      const double k = wave_number(omega, env);
      EXPECT_NEAR(omega * omega, env.g * k * std::tanh(k * h), 1e-12 * omega * omega) << h << " " << omega;
      EXPECT_NEAR(wave_frequency(k, env), omega, 1e-12 * omega);
    }
  }
  env.depth = 1.0;
  EXPECT_NEAR(wave_number(0.01, env), 0.01 / std::sqrt(9.81), 1e-8);  // shallow water: k = w/sqrt(gh)
  env.depth = 1000.0;
  EXPECT_NEAR(wave_number(3.0, env), 9.0 / 9.81, 1e-12);  // deep limit
}

TEST(Environment, ValidateNamesTheField) {
  Environment env;
  env.rho = -1.0;
  try {
    env.validate({"case.toml", 7});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "rho");
    EXPECT_NE(std::string(e.what()).find("case.toml:7"), std::string::npos);
  }
  env = {};
  env.g = 0.0;
  EXPECT_THROW(env.validate(), InputError);
  env = {};
  env.depth = 0.0;  // zero is not a sentinel for deep water
  EXPECT_THROW(env.validate(), InputError);
  env.depth = std::nan("");
  EXPECT_THROW(env.validate(), InputError);
  // The ranges and their message, stated once for validate() and the case reader.
  env = {};
  env.rho = 1e-300;
  try {
    env.validate({"command line", 0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "rho");
    EXPECT_EQ(e.message(), "must lie within 0.001 and 1e+05 kg/m^3");
  }
  EXPECT_EQ(Environment::rho_range_error(1e-300), "must lie within 0.001 and 1e+05 kg/m^3");
  EXPECT_EQ(Environment::g_range_error(1e308), "must lie within 0.001 and 1000 m/s^2");
  EXPECT_EQ(Environment::rho_range_error(Environment::rho_max), "");
  EXPECT_EQ(Environment::g_range_error(Environment::g_min), "");
  EXPECT_NE(Environment::g_range_error(std::nan("")), "");
  EXPECT_NE(Environment{}.describe().find("depth=inf"), std::string::npos);
}

TEST(IncidentWave, PotentialElevationAndPressureAgree) {
  for (double depth : {kDeepWater, 20.0}) {
    IncidentWave w;
    w.omega = 1.1;
    w.heading = 2.3;
    w.amplitude = 0.7;
    w.env.depth = depth;
    const double k = w.wave_number();
    // zeta = -(1/g) dPhi/dt at z = 0  ->  zeta = -(i omega / g) phi
    const Vector3d surface(1.7, -0.4, 0.0);
    const cdouble zeta = cdouble(0.0, -w.omega / w.env.g) * w.potential(surface);
    EXPECT_NEAR(std::abs(zeta - w.elevation(surface.x(), surface.y())), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(w.elevation(0, 0) - 0.7), 0.0, 1e-14);
    // Froude-Krylov pressure p = rho g zeta Z(z)
    const Vector3d p(0.3, 0.2, -2.0);
    const double Z = std::isinf(depth) ? std::exp(k * p.z()) : std::cosh(k * (p.z() + depth)) / std::cosh(k * depth);
    EXPECT_NEAR(std::abs(w.pressure(p) - w.env.rho * w.env.g * Z * w.elevation(p.x(), p.y())), 0.0,
                1e-9 * w.env.rho * w.env.g);
    // velocity = gradient of the potential (central differences)
    const double h = 1e-5;
    for (int c = 0; c < 3; ++c) {
      Vector3d a = p, b = p;
      a[c] += h;
      b[c] -= h;
      const cdouble fd = (w.potential(a) - w.potential(b)) / (2 * h);
      EXPECT_NEAR(std::abs(fd - w.velocity(p)[c]), 0.0, 1e-7 * std::abs(w.potential(p)) * k);
    }
    // free-surface condition: -omega^2 phi + g dphi/dz = 0 at z = 0
    EXPECT_NEAR(std::abs(-w.omega * w.omega * w.potential(surface) + w.env.g * w.velocity(surface).z()), 0.0,
                1e-10 * w.omega * w.omega * std::abs(w.potential(surface)));
  }
}

TEST(IncidentWave, FiniteDepthProfileDoesNotOverflow) {
  IncidentWave w;
  w.omega = 20.0;
  w.env.depth = 5000.0;  // k h ~ 2e5
  EXPECT_TRUE(std::isfinite(std::abs(w.potential({0, 0, -1.0}))));
  EXPECT_NEAR(std::abs(w.potential({0, 0, -0.01})), w.env.g / w.omega * std::exp(-0.01 * w.wave_number()), 1e-9);
}
