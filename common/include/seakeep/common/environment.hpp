#pragma once
// The fluid: density, gravity and water depth, explicit in every computation and echoed
// into every output file.
#include <string>

#include "seakeep/common/conventions.hpp"
#include "seakeep/common/errors.hpp"

namespace seakeep {

struct Environment {
  double rho = 1025.0;        ///< water density, kg/m^3
  double g = 9.81;            ///< gravitational acceleration, m/s^2
  double depth = kDeepWater;  ///< water depth h, m; +inf for deep water

  /// Accepted ranges: wide enough for nondimensional runs (rho = g = 1); beyond them
  /// products such as rho g V over- or underflow (rho = 1e-300 gave NaN RAOs).
  static constexpr double rho_min = 1e-3, rho_max = 1e5;  ///< kg/m^3
  static constexpr double g_min = 1e-3, g_max = 1e3;      ///< m/s^2

  /// Why a density or gravity is refused, "" when it lies within [rho_min, rho_max]
  /// ([g_min, g_max]): "must lie within 0.001 and 1e+05 kg/m^3". The one statement of the
  /// ranges and their message, for validate() and for the case reader (which adds file and line).
  static std::string rho_range_error(double rho);
  static std::string g_range_error(double g);

  bool deep_water() const { return std::isinf(depth); }
  /// Throws InputError naming the field when rho or g is outside its range or depth is not
  /// a positive number.
  void validate(const SourceLocation& where = {}) const;
  /// "rho=1025 kg/m^3, g=9.81 m/s^2, depth=inf" — the echo written into output headers.
  std::string describe() const;
};

/// Wave number k (rad/m) from the dispersion relation omega^2 = g k tanh(k h)
/// (deep water: k = omega^2 / g). Newton iteration to 1e-14 relative.
double wave_number(double omega, const Environment& env);
/// Circular frequency from the wave number: omega = sqrt(g k tanh(k h)).
double wave_frequency(double wave_number, const Environment& env);
/// Wavelength lambda = 2 pi / k for the given frequency.
double wavelength(double omega, const Environment& env);

}  // namespace seakeep
