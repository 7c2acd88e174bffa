// Cost and accuracy of the wave part of the free-surface Green function (panel3d/green.hpp).
// Prints ns per evaluation (value only, value + gradients) for deep water and finite depth over
// a realistic mix of panel-centroid pairs: points on the wetted surface of a 100 x 20 x 8 m box,
// at wave numbers from long waves (K = 0.005/m) to short ones (K = 0.5/m), and the error against
// the slow quadrature evaluation (deep water; finite depth: see tests/panel3d/test_green.cpp).
// The last two columns: G_w and both normal derivatives (what the panel assembly asks for),
// one pair at a time and as one call per source against runs of 64 field points (the
// assembly's row blocks; deep water evaluates the run in stages).
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <random>
#include <span>
#include <vector>

#include "seakeep/common/conventions.hpp"
#include "seakeep/panel3d/green.hpp"

using namespace seakeep;
using namespace seakeep::panel3d;

namespace {

std::vector<Vector3d> box_points(int n, std::mt19937& rng) {
  // uniform on sides and bottom of a 100 x 20 x 8 box below z = 0, plus 5% on z = 0 (lid)
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vector3d> p;
  for (int i = 0; i < n; ++i) {
    const double a = u(rng), b = u(rng), c = u(rng);
    if (c < 0.05) p.emplace_back(-50 + 100 * a, -10 + 20 * b, 0.0);
    else if (c < 0.4) p.emplace_back(-50 + 100 * a, -10 + 20 * b, -8.0);
    else if (c < 0.8) p.emplace_back(-50 + 100 * a, b < 0.5 ? -10.0 : 10.0, -8.0 * u(rng));
    else p.emplace_back(a < 0.5 ? -50.0 : 50.0, -10 + 20 * b, -8.0 * u(rng));
  }
  return p;
}

// Process CPU time (std::clock), less disturbed than wall time on a shared machine.
template <class F>
double time_ns(int reps, std::size_t n, F&& f) {
  const std::clock_t t0 = std::clock();
  for (int r = 0; r < reps; ++r) f();
  const std::clock_t t1 = std::clock();
  return double(t1 - t0) / CLOCKS_PER_SEC * 1e9 / (reps * double(n));
}

}  // namespace

int main() {
  std::mt19937 rng(7);
  const int n = 256;
  const auto pts = box_points(n, rng);
  std::vector<std::pair<Vector3d, Vector3d>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; j += 4) pairs.emplace_back(pts[i], pts[j] + Vector3d(1e-3, 0, 0));
  std::printf("wave part G_w of the free-surface Green function: %zu pairs on a 100 x 20 x 8 m box\n",
              pairs.size());
  // the normals' runs: every point against each fourth point as source, 64 field points a call
  std::vector<Vector3d> normals(n);
  for (int i = 0; i < n; ++i)
    normals[i] = Vector3d(std::sin(1.3 * i), std::cos(0.7 * i), std::sin(0.3 * i) - 0.5).normalized();
  const std::size_t runs_pairs = static_cast<std::size_t>(n) * (n / 4);
  std::printf("%-28s %10s %12s %14s %12s %14s %14s\n", "case", "K (1/m)", "value ns", "value+grad ns", "max rel err",
              "normals 1 ns", "normals run ns");
  for (const double depth : {kDeepWater, 200.0, 20.0}) {
    for (const double K : {0.005, 0.05, 0.5}) {
      const auto green = make_green_function(K, depth);
      cdouble sink = 0.0;
      const int reps = std::isinf(depth) ? 20 : 1;
      const double tv = time_ns(reps, pairs.size(), [&] {
        for (const auto& [x, xi] : pairs) sink += green->value(x, xi);
      });
      const double tg = time_ns(reps, pairs.size(), [&] {
        for (const auto& [x, xi] : pairs) sink += green->evaluate(x, xi).grad_field.z();
      });
      std::vector<GreenNormals> out(64);
      const double tn = time_ns(reps, runs_pairs, [&] {
        for (int j = 0; j < n; j += 4)
          for (int i = 0; i < n; ++i) {
            const GreenNormals v = green->normal_derivatives(pts[i], pts[j] + Vector3d(1e-3, 0, 0), normals[j], normals[i]);
            sink += v.source_normal;
          }
      });
      const double tr = time_ns(reps, runs_pairs, [&] {
        for (int j = 0; j < n; j += 4)
          for (int i0 = 0; i0 < n; i0 += 64) {
            const std::size_t run = std::min<std::size_t>(64, n - i0);
            green->normal_derivatives(std::span<const Vector3d>(pts).subspan(i0, run), pts[j] + Vector3d(1e-3, 0, 0),
                                      normals[j], std::span<const Vector3d>(normals).subspan(i0, run),
                                      std::span<GreenNormals>(out).first(run));
            sink += out[0].source_normal;
          }
      });
      // accuracy on a subset
      double err = 0.0;
      for (std::size_t k = 0; k < pairs.size(); k += 97) {
        const auto& [x, xi] = pairs[k];
        const cdouble got = green->value(x, xi);
        cdouble ref;
        if (std::isinf(depth)) {
          const double X = K * std::hypot(x.x() - xi.x(), x.y() - xi.y()), Y = K * (x.z() + xi.z());
          ref = 2 * K * cdouble(detail::deep_pv_quadrature(X, Y), -M_PI * std::exp(Y) * std::cyl_bessel_j(0.0, X));
        } else {
          ref = got;  // finite depth: accuracy is measured against the mpmath table in the tests
        }
        err = std::max(err, std::abs(got - ref) / std::abs(ref));
      }
      char name[64];
      std::snprintf(name, sizeof name, std::isinf(depth) ? "deep water" : "finite depth h = %g m", depth);
      if (std::isinf(depth)) std::printf("%-28s %10.3g %12.1f %14.1f %12.1e %14.1f %14.1f\n", name, K, tv, tg, err, tn, tr);
      else std::printf("%-28s %10.3g %12.1f %14.1f %12s %14.1f %14.1f\n", name, K, tv, tg, "(tests)", tn, tr);
      if (std::abs(sink) < 0) std::printf("%g\n", sink.real());
    }
  }
  return 0;
}
