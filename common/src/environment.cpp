#include "seakeep/common/environment.hpp"

#include <cmath>

namespace seakeep {

namespace {

std::string range_error(double value, double lo, double hi, const char* unit) {
  if (value >= lo && value <= hi) return {};
  return "must lie within " + format_number(lo) + " and " + format_number(hi) + " " + unit;
}

}  // namespace

std::string Environment::rho_range_error(double rho) { return range_error(rho, rho_min, rho_max, "kg/m^3"); }

std::string Environment::g_range_error(double g) { return range_error(g, g_min, g_max, "m/s^2"); }

void Environment::validate(const SourceLocation& where) const {
  auto check = [&](double value, const char* key, const char* unit, std::string (*out_of_range)(double)) {
    if (!std::isfinite(value) || value <= 0.0)
      throw InputError(where, key, format_number(value),
                       std::string("must be a positive finite number (") + unit + ")");
    if (const std::string why = out_of_range(value); !why.empty())
      throw InputError(where, key, format_number(value), why);
  };
  check(rho, "rho", "kg/m^3", &rho_range_error);
  check(g, "g", "m/s^2", &g_range_error);
  if (std::isnan(depth) || depth <= 0.0)
    throw InputError(where, "depth", format_number(depth),
                     "must be a positive number of metres or \"inf\" for deep water");
}

std::string Environment::describe() const {
  return "rho=" + format_number(rho) + " kg/m^3, g=" + format_number(g) +
         " m/s^2, depth=" + (deep_water() ? std::string("inf") : format_number(depth) + " m");
}

double wave_number(double omega, const Environment& env) {
  const double k_deep = omega * omega / env.g;
  if (env.deep_water()) return k_deep;
  const double h = env.depth;
  // Solve f(k) = k tanh(k h) - k_deep = 0 by Newton from a start that is exact in the
  // deep and shallow limits (Eckart-type guess); f is convex, so it converges monotonically.
  const double x0 = k_deep * h;
  double k = (x0 > 10.0) ? k_deep : k_deep / std::sqrt(std::tanh(x0));
  for (int it = 0; it < 60; ++it) {
    const double t = std::tanh(k * h);
    const double f = k * t - k_deep;
    const double df = t + k * h * (1.0 - t * t);
    const double step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-15 * k) break;
  }
  return k;
}

double wave_frequency(double k, const Environment& env) {
  return std::sqrt(env.g * k * (env.deep_water() ? 1.0 : std::tanh(k * env.depth)));
}

double wavelength(double omega, const Environment& env) {
  return 2.0 * std::numbers::pi / wave_number(omega, env);
}

}  // namespace seakeep
