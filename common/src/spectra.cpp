#include "seakeep/common/spectra.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/gamma.hpp>

#include "seakeep/common/conventions.hpp"
#include "seakeep/common/errors.hpp"
#include "seakeep/common/interpolation.hpp"

namespace seakeep {
namespace {

constexpr double pi = std::numbers::pi;

double bretschneider(double hs, double tp, double w) {
  if (w <= 0.0) return 0.0;
  const double wp = 2.0 * pi / tp;
  const double r = wp / w, r4 = r * r * r * r;
  return 5.0 / 16.0 * hs * hs * r4 / w * std::exp(-1.25 * r4);
}

double peak_factor(const SeaState& sea, double w) {
  if (sea.kind != SpectrumKind::jonswap) return 1.0;
  const double wp = 2.0 * pi / sea.tp;
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double d = (w - wp) / (sigma * wp);
  return std::pow(sea.gamma, std::exp(-0.5 * d * d));
}

// int_0^inf S_B(w) * peak factor dw, in the variable u = wp / w (smooth, finite range).
double unscaled_m0(const SeaState& sea) {
  const double wp = 2.0 * pi / sea.tp;
  auto integrand = [&](double u) {
    if (u <= 0.0) return 0.0;
    const double w = wp / u;
    return bretschneider(sea.hs, sea.tp, w) * peak_factor(sea, w) * wp / (u * u);
  };
  double error = 0.0;
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(integrand, 0.0, 6.0, 15, 1e-13, &error);
}

double normalisation(const SeaState& sea) {
  if (sea.kind != SpectrumKind::jonswap || sea.gamma == 1.0) return 1.0;
  return sea.hs * sea.hs / 16.0 / unscaled_m0(sea);
}

}  // namespace

void SeaState::validate() const {
  if (!(hs > 0.0) || !std::isfinite(hs)) throw InputError({}, "sea.hs", format_number(hs), "must be a positive height in m");
  if (!(tp > 0.0) || !std::isfinite(tp)) throw InputError({}, "sea.tp", format_number(tp), "must be a positive period in s");
  if (kind == SpectrumKind::jonswap && !(gamma >= 1.0 && gamma <= 20.0))
    throw InputError({}, "sea.gamma", format_number(gamma), "JONSWAP gamma must lie in [1, 20]");
  if (!(spreading_s >= 0.0) || !std::isfinite(spreading_s))
    throw InputError({}, "sea.spreading_s", format_number(spreading_s), "must be >= 0 (0 = long-crested)");
}

std::string SeaState::describe() const {
  std::string text = kind == SpectrumKind::jonswap ? "JONSWAP" : "Bretschneider (ITTC)";
  text += " Hs=" + format_number(hs) + " m, Tp=" + format_number(tp) + " s";
  if (kind == SpectrumKind::jonswap) text += ", gamma=" + format_number(gamma);
  text += spreading_s > 0 ? ", cos^2s spreading s=" + format_number(spreading_s) : ", long-crested";
  return text;
}

double spectral_density(const SeaState& sea, double omega) {
  return normalisation(sea) * bretschneider(sea.hs, sea.tp, omega) * peak_factor(sea, omega);
}

std::vector<double> spectral_density(const SeaState& sea, const std::vector<double>& omega) {
  const double scale = normalisation(sea);  // one numerical m0 for all frequencies
  std::vector<double> out;
  out.reserve(omega.size());
  for (double w : omega) out.push_back(scale * bretschneider(sea.hs, sea.tp, w) * peak_factor(sea, w));
  return out;
}

double wave_spectrum_m0(const SeaState& sea) { return normalisation(sea) * unscaled_m0(sea); }

std::vector<std::pair<double, double>> spreading_directions(const SeaState& sea, double mean_heading, int n) {
  if (sea.spreading_s == 0.0) return {{mean_heading, 1.0}};
  n = std::max(3, n | 1);
  std::vector<std::pair<double, double>> directions;
  const double s = sea.spreading_s;
  const double c = std::tgamma(s + 1.0) / (std::sqrt(pi) * std::tgamma(s + 0.5));
  const double h = pi / n;  // n cells of width pi/n over [-pi/2, pi/2], midpoints
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = -0.5 * pi + (i + 0.5) * h;
    const double w = c * std::pow(std::cos(t), 2.0 * s) * h;
    directions.emplace_back(mean_heading + t, w);
    total += w;
  }
  for (auto& d : directions) d.second /= total;  // exact sum 1 after discretisation
  return directions;
}

namespace {

void check_grid(const std::vector<double>& omega, const std::vector<double>& h2) {
  if (omega.size() < 2 || omega.size() != h2.size())
    throw InputError("response statistics need at least two frequencies with one |H|^2 each");
  for (std::size_t i = 1; i < omega.size(); ++i)
    if (!(omega[i] > omega[i - 1])) throw InputError("response statistics need ascending frequencies");
}

}  // namespace

SampledSpectrum sample_spectrum(const SeaState& sea, double omega_min, double omega_max, const Environment& env) {
  if (!(omega_min > 0.0) || !(omega_max > omega_min))
    throw InputError("sample_spectrum: need 0 < omega_min < omega_max, got " + format_number(omega_min) + ", " +
                     format_number(omega_max));
  const double scale = normalisation(sea);  // one numerical m0 for the whole grid
  const int n = 4000;
  const double h = (omega_max - omega_min) / n;
  SampledSpectrum s;
  s.wave_m0 = sea.hs * sea.hs / 16.0;
  for (int i = 0; i <= n; ++i) {
    const double w = omega_min + i * h;
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s.omega.push_back(w);
    s.density.push_back(scale * bretschneider(sea.hs, sea.tp, w) * peak_factor(sea, w) * weight * h / 3.0);
    s.wave_number.push_back(wave_number(w, env));
  }
  return s;
}

ResponseStatistics response_statistics(const std::vector<double>& omega, const std::vector<double>& h2,
                                       const SeaState& sea, double speed, double heading, const Environment& env) {
  check_grid(omega, h2);
  return response_statistics(omega, h2, sample_spectrum(sea, omega.front(), omega.back(), env), speed, heading);
}

ResponseStatistics response_statistics(const std::vector<double>& omega, const std::vector<double>& h2,
                                       const SampledSpectrum& sampled, double speed, double heading) {
  check_grid(omega, h2);
  if (sampled.omega.empty() || std::abs(sampled.omega.front() - omega.front()) > 1e-12 * omega.back() ||
      std::abs(sampled.omega.back() - omega.back()) > 1e-12 * omega.back())
    throw InputError("response statistics: the sampled spectrum spans another frequency range than the RAO");
  ResponseStatistics r;
  double covered = 0.0;
  for (std::size_t i = 0; i < sampled.omega.size(); ++i) {
    const double w = sampled.omega[i], s = sampled.density[i];
    const double we = encounter_frequency(w, sampled.wave_number[i], speed, heading);
    const double f = interpolate_or_zero(omega, h2, w) * s;
    r.m0 += f;
    r.m2 += f * we * we;
    r.m4 += f * we * we * we * we;
    covered += s;
  }
  r.covered_fraction = covered / sampled.wave_m0;
  r.significant_amplitude = 2.0 * std::sqrt(r.m0);
  r.significant_double_amplitude = 4.0 * std::sqrt(r.m0);
  r.zero_crossing_period = r.m2 > 0.0 ? 2.0 * pi * std::sqrt(r.m0 / r.m2) : 0.0;
  return r;
}

std::vector<double> response_spectrum(const std::vector<double>& omega, const std::vector<double>& h2,
                                      const SeaState& sea, double speed, double heading, const Environment& env) {
  return response_spectrum(omega, h2, spectral_density(sea, omega), speed, heading, env);
}

std::vector<double> response_spectrum(const std::vector<double>& omega, const std::vector<double>& h2,
                                      const std::vector<double>& wave, double speed, double heading,
                                      const Environment& env) {
  check_grid(omega, h2);
  if (wave.size() != omega.size())
    throw InputError("response spectrum: need one wave spectral density per frequency, got " +
                     std::to_string(wave.size()) + " for " + std::to_string(omega.size()));
  std::vector<double> out;
  out.reserve(omega.size());
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double w = omega[i];
    // d(we)/dw = 1 - U cos(beta) dk/dw, with dk/dw = 1 / group velocity
    const double dw = 1e-6 * w;
    const double dkdw = (wave_number(w + dw, env) - wave_number(w - dw, env)) / (2.0 * dw);
    const double jacobian = std::abs(1.0 - speed * std::cos(heading) * dkdw);
    out.push_back(jacobian > 0.0 ? h2[i] * wave[i] / jacobian : std::numeric_limits<double>::infinity());
  }
  return out;
}

}  // namespace seakeep
