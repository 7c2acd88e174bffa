#include "seakeep/common/spectra.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "seakeep/common/errors.hpp"
#include "seakeep/common/interpolation.hpp"

using namespace seakeep;
constexpr double pi = std::numbers::pi;

namespace {

// A smooth |H|^2 with a hump at 0.9 rad/s on count + 1 frequencies from `first` by `step`.
void humped_rao(double first, double step, int count, std::vector<double>& omega, std::vector<double>& h2) {
  for (int i = 0; i <= count; ++i) {
    omega.push_back(first + step * i);
    h2.push_back(std::exp(-std::pow(omega.back() - 0.9, 2)) + 0.1);
  }
}

}  // namespace

TEST(Spectra, AreaIsHsSquaredOverSixteen) {
  for (SpectrumKind kind : {SpectrumKind::bretschneider, SpectrumKind::jonswap})
    for (double gamma : {1.0, 3.3, 7.0}) {
      SeaState sea{kind, 3.0, 9.0, gamma, 0.0};
      EXPECT_NEAR(wave_spectrum_m0(sea) / (9.0 / 16.0), 1.0, 1e-9);
    }
}

TEST(Spectra, PeakIsAtTheGivenPeriod) {
  for (SpectrumKind kind : {SpectrumKind::bretschneider, SpectrumKind::jonswap}) {
    SeaState sea{kind, 2.0, 8.0, 3.3, 0.0};
    const double wp = 2 * pi / 8.0;
    EXPECT_GT(spectral_density(sea, wp), spectral_density(sea, wp * 0.98));
    EXPECT_GT(spectral_density(sea, wp), spectral_density(sea, wp * 1.02));
  }
  // Bretschneider closed form at the peak: S(wp) = 5/16 Hs^2 / wp e^{-5/4}
  SeaState b{SpectrumKind::bretschneider, 2.0, 8.0, 1.0, 0.0};
  const double wp = 2 * pi / 8.0;
  EXPECT_NEAR(spectral_density(b, wp), 5.0 / 16.0 * 4.0 / wp * std::exp(-1.25), 1e-12);
  // JONSWAP with gamma 3.3 is 3.3 x the (rescaled) Bretschneider peak
  SeaState j{SpectrumKind::jonswap, 2.0, 8.0, 3.3, 0.0};
  const double a = wave_spectrum_m0(j) / 0.25;  // = 1: the normalisation is inside
  EXPECT_NEAR(a, 1.0, 1e-9);
  EXPECT_GT(spectral_density(j, wp) / spectral_density(b, wp), 2.0);  // A(3.3) * 3.3 ~ 2.6
  EXPECT_LT(spectral_density(j, wp) / spectral_density(b, wp), 3.3);
}

// issue 4: m0 from a flat RAO of 1 equals the wave spectrum's m0 (Hs^2/16) within 0.5 %.
TEST(Spectra, FlatRaoGivesTheWaveSpectrum) {
  const SeaState sea{SpectrumKind::jonswap, 3.0, 9.0, 3.3, 0.0};
  std::vector<double> omega, ones;
  for (int i = 0; i <= 200; ++i) {
    omega.push_back(0.2 + 0.02 * i);  // 0.2 .. 4.2 rad/s
    ones.push_back(1.0);
  }
  const Environment env;
  const ResponseStatistics r = response_statistics(omega, ones, sea, 0.0, pi, env);
  EXPECT_NEAR(r.m0 / (9.0 / 16.0), 1.0, 5e-3);
  EXPECT_NEAR(r.covered_fraction, r.m0 / (9.0 / 16.0), 1e-12);
  EXPECT_NEAR(r.significant_amplitude, 2 * std::sqrt(r.m0), 1e-15);
  EXPECT_NEAR(r.significant_double_amplitude, 3.0, 0.01);  // 4 sqrt(m0) = Hs
  // zero speed: Tz of the waves; JONSWAP gamma 3.3: Tz/Tp ~ 0.78 (DNV-RP-C205 sec. 3.5.5)
  EXPECT_NEAR(r.zero_crossing_period / 9.0, 0.78, 0.01);
  // head seas at speed: same m0 (moments over absolute frequency), shorter encounter period
  const ResponseStatistics h = response_statistics(omega, ones, sea, 10.0, pi, env);
  EXPECT_NEAR(h.m0, r.m0, 1e-12);
  EXPECT_LT(h.zero_crossing_period, r.zero_crossing_period);
}

// The spectrum sampled once (spectral_responses samples it once per frequency range) gives
// the moments of an independent quadrature, for any response, speed and heading, in finite
// depth too; a range other than the RAO's is an error.
TEST(Spectra, SampledSpectrumGivesTheSameStatistics) {
  const SeaState sea{SpectrumKind::jonswap, 2.5, 8.0, 2.0, 0.0};
  Environment env;
  env.depth = 20.0;
  std::vector<double> omega, h2;
  humped_rao(0.25, 0.05, 60, omega, h2);
  const SampledSpectrum sampled = sample_spectrum(sea, omega.front(), omega.back(), env);
  // An independent quadrature: the trapezoidal rule on 200000 intervals of the point-wise
  // spectral_density and the interpolated |H|^2 (the Simpson sub-grid's 4000 intervals agree
  // to ~1e-7 across the RAO grid's kinks).
  const int n = 200000;
  const double h = (omega.back() - omega.front()) / n;
  std::vector<double> fine(n + 1), k_fine(n + 1), hs2(n + 1);
  for (int i = 0; i <= n; ++i) {
    fine[i] = omega.front() + i * h;
    k_fine[i] = wave_number(fine[i], env);
    hs2[i] = interpolate_clamped(omega, h2, fine[i]);
  }
  const std::vector<double> s_fine = spectral_density(sea, fine);
  auto moments = [&](double U, double beta) {
    std::array<double, 3> m{0.0, 0.0, 0.0};
    for (int i = 0; i <= n; ++i) {
      const double f = hs2[i] * s_fine[i] * ((i == 0 || i == n) ? 0.5 * h : h);
      const double we = fine[i] - k_fine[i] * U * std::cos(beta);
      m[0] += f, m[1] += f * we * we, m[2] += f * we * we * we * we;
    }
    return m;
  };
  for (double U : {0.0, 4.0})
    for (double beta : {pi, 0.6 * pi, 0.0}) {
      const ResponseStatistics a = response_statistics(omega, h2, sea, U, beta, env);
      const ResponseStatistics b = response_statistics(omega, h2, sampled, U, beta);
      const std::array<double, 3> m = moments(U, beta);
      EXPECT_NEAR(b.m0, m[0], 1e-6 * m[0]);
      EXPECT_NEAR(b.m2, m[1], 1e-6 * m[1]);
      EXPECT_NEAR(b.m4, m[2], 1e-6 * m[2]);
      EXPECT_NEAR(b.m0, a.m0, 1e-13 * a.m0);  // the per-call form samples the same way
      EXPECT_NEAR(b.covered_fraction, a.covered_fraction, 1e-13);
      EXPECT_GT(a.m0, 0.0);
    }
  std::vector<double> shorter(omega.begin(), omega.end() - 1), h2_shorter(h2.begin(), h2.end() - 1);
  EXPECT_THROW(response_statistics(shorter, h2_shorter, sampled, 0.0, pi), InputError);
  EXPECT_THROW(sample_spectrum(sea, 1.0, 1.0, env), InputError);
}

TEST(Spectra, ResponseSpectrumConservesEnergyOnEncounterFrequency) {
  // int S_R(we) dwe = int |H|^2 S(w) dw for head seas (monotone mapping)
  const SeaState sea{SpectrumKind::bretschneider, 2.0, 7.0, 1.0, 0.0};
  const Environment env;
  std::vector<double> omega, h2;
  for (int i = 0; i <= 2000; ++i) {
    omega.push_back(0.3 + 0.0015 * i);
    h2.push_back(1.0 / (1.0 + omega.back()));
  }
  const double U = 5.0;
  const auto sr = response_spectrum(omega, h2, sea, U, pi, env);
  double area = 0.0;
  for (std::size_t i = 1; i < omega.size(); ++i) {
    const double we0 = omega[i - 1] + omega[i - 1] * omega[i - 1] / 9.81 * U;
    const double we1 = omega[i] + omega[i] * omega[i] / 9.81 * U;
    area += 0.5 * (sr[i - 1] + sr[i]) * (we1 - we0);
  }
  const ResponseStatistics r = response_statistics(omega, h2, sea, U, pi, env);
  EXPECT_NEAR(area / r.m0, 1.0, 1e-4);
}

// The response spectrum from a wave spectrum evaluated once (spectral_responses does so per
// frequency grid) against the closed form in deep water, dk/dw = 2 w / g; the same numbers
// as the per-call form; one density per frequency or an error.
TEST(Spectra, ResponseSpectrumFromAnEvaluatedWaveSpectrum) {
  const SeaState sea{SpectrumKind::jonswap, 2.5, 8.0, 3.3, 0.0};
  const Environment env;
  std::vector<double> omega, h2;
  humped_rao(0.3, 0.04, 40, omega, h2);
  const std::vector<double> wave = spectral_density(sea, omega);
  for (double U : {0.0, 4.0})
    for (double beta : {pi, 0.6 * pi, 0.0}) {
      const std::vector<double> a = response_spectrum(omega, h2, wave, U, beta, env);
      const std::vector<double> b = response_spectrum(omega, h2, sea, U, beta, env);
      ASSERT_EQ(a.size(), omega.size());
      for (std::size_t i = 0; i < omega.size(); ++i) {
        const double w = omega[i];
        const double jacobian = std::abs(1.0 - U * std::cos(beta) * 2.0 * w / env.g);
        const double exact = h2[i] * spectral_density(sea, w) / jacobian;
        // dk/dw by central differences: ~1e-10 relative, amplified where the jacobian is small
        EXPECT_NEAR(a[i], exact, 1e-9 * exact / jacobian) << U << " " << beta << " " << w;
        EXPECT_EQ(a[i], b[i]);
      }
    }
  const std::vector<double> shorter(wave.begin(), wave.end() - 1);
  EXPECT_THROW(response_spectrum(omega, h2, shorter, 0.0, pi, env), InputError);
}

TEST(Spectra, SpreadingWeights) {
  const SeaState long_crested{SpectrumKind::jonswap, 1, 8, 3.3, 0.0};
  const auto one = spreading_directions(long_crested, pi);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].first, pi);
  EXPECT_EQ(one[0].second, 1.0);
  const SeaState spread{SpectrumKind::jonswap, 1, 8, 3.3, 2.0};
  const auto d = spreading_directions(spread, pi, 31);
  ASSERT_EQ(d.size(), 31u);
  double total = 0.0, mean = 0.0, second = 0.0;
  for (const auto& [theta, w] : d) {
    total += w;
    mean += w * (theta - pi);
    second += w * std::cos(theta - pi) * std::cos(theta - pi);
  }
  EXPECT_NEAR(total, 1.0, 1e-14);
  EXPECT_NEAR(mean, 0.0, 1e-14);
  // E[cos^2] for cos^{2s} with s = 2: (2s+1)/(2s+2) = 5/6
  EXPECT_NEAR(second, 5.0 / 6.0, 2e-3);
}

TEST(Spectra, Validation) {
  EXPECT_THROW((SeaState{SpectrumKind::jonswap, 0.0, 8, 3.3, 0}.validate()), InputError);
  EXPECT_THROW((SeaState{SpectrumKind::jonswap, 1.0, -8, 3.3, 0}.validate()), InputError);
  EXPECT_THROW((SeaState{SpectrumKind::jonswap, 1.0, 8, 0.5, 0}.validate()), InputError);
  EXPECT_THROW((SeaState{SpectrumKind::jonswap, 1.0, 8, 3.3, -1}.validate()), InputError);
  EXPECT_NO_THROW((SeaState{SpectrumKind::bretschneider, 1.0, 8, 0.0, 0}.validate()));
}
