// Strip theory driver: options from [strip], sections at the stations, one Frank solve per
// section and distinct |omega_e|, the strip integrals, motions and the derived responses.
#include "seakeep/strip/strip_theory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>

#include "seakeep/common/conventions.hpp"
#include "seakeep/common/errors.hpp"
#include "seakeep/common/motion.hpp"
#include "seakeep/offsets/hydrostatics.hpp"

namespace seakeep::strip {
namespace {

const std::vector<std::string> kStripKeys = {"stations",      "station_spacing",       "variant",
                                             "transom_terms", "roll_damping",          "roll_damping_fraction",
                                             "bilge_keel",    "roll_amplitude_deg",    "kinematic_viscosity",
                                             "segments",      "frequency_grid"};

std::string choice_hint(const std::string& value, const std::vector<std::string>& choices) {
  const std::string hint = closest_match(value, choices);
  return hint.empty() ? std::string() : " (did you mean \"" + hint + "\"?)";
}

const char* variant_name(StripVariant v) { return v == StripVariant::stf ? "stf" : "ordinary"; }
const char* spacing_name(StationSpacing s) { return s == StationSpacing::uniform ? "uniform" : "cosine"; }
const char* damping_name(RollDampingModel m) {
  return m == RollDampingModel::ikeda ? "ikeda" : (m == RollDampingModel::fraction ? "fraction" : "none");
}

// Distinct values of a sorted list (relative tolerance 1e-10).
std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || std::abs(x - out.back()) > 1e-10 * std::max(1.0, std::abs(x))) out.push_back(x);
  return out;
}
int index_of(const std::vector<double>& sorted, double value) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), value - 1e-10 * std::max(1.0, std::abs(value)));
  return static_cast<int>(it - sorted.begin());
}

}  // namespace

// ------------------------------------------------------------------------------------------
// Options
// ------------------------------------------------------------------------------------------
void StripOptions::validate() const {
  auto fail = [](const std::string& key, const std::string& value, const std::string& msg) {
    throw InputError(SourceLocation{"StripOptions", 0}, "strip." + key, value, msg);
  };
  if (stations < 3 || stations > 401) fail("stations", std::to_string(stations), "must be between 3 and 401");
  if (!(roll_damping_fraction >= 0.0 && roll_damping_fraction < 1.0))
    fail("roll_damping_fraction", format_number(roll_damping_fraction), "must lie in [0, 1) (a fraction of critical)");
  if (!(roll_amplitude > 0.0 && roll_amplitude < 0.8))
    fail("roll_amplitude_deg", format_number(rad_to_deg(roll_amplitude)), "must lie in (0, 45) degrees");
  if (!(kinematic_viscosity > 0.0 && kinematic_viscosity < 1e-3))
    fail("kinematic_viscosity", format_number(kinematic_viscosity), "must lie in (0, 1e-3) m^2/s");
  if (bilge_keel) {
    if (!(bilge_keel->length > 0.0)) fail("bilge_keel.length", format_number(bilge_keel->length), "must be > 0 m");
    if (!(bilge_keel->height > 0.0)) fail("bilge_keel.height", format_number(bilge_keel->height), "must be > 0 m");
  }
  if (frequency_grid != 0 && (frequency_grid < 8 || frequency_grid > 400))
    fail("frequency_grid", std::to_string(frequency_grid), "must be 0 (solve every |omega_e|) or between 8 and 400");
  frank.validate();
}

std::vector<std::string> StripOptions::describe() const {
  // Values equal to the defaults are marked [default] (as the case echo does).
  const StripOptions d;
  auto tag = [](bool is_default) { return is_default ? std::string(" [default]") : std::string(); };
  std::vector<std::string> out;
  out.push_back("strip.stations = " + std::to_string(stations) + tag(stations == d.stations));
  out.push_back(std::string("strip.station_spacing = \"") + spacing_name(spacing) + "\"" + tag(spacing == d.spacing));
  out.push_back(std::string("strip.variant = \"") + variant_name(variant) + "\"" + tag(variant == d.variant));
  out.push_back("strip.transom_terms = " +
                (transom_terms ? std::string(*transom_terms ? "true" : "false") : std::string("auto (on for a transom stern)")) +
                tag(transom_terms == d.transom_terms));
  out.push_back(std::string("strip.roll_damping = \"") + damping_name(roll_damping) + "\"" +
                tag(roll_damping == d.roll_damping));
  if (roll_damping == RollDampingModel::fraction)
    out.push_back("strip.roll_damping_fraction = " + format_number(roll_damping_fraction) + " of critical" +
                  tag(roll_damping_fraction == d.roll_damping_fraction));
  if (roll_damping == RollDampingModel::ikeda) {
    out.push_back("strip.roll_amplitude_deg = " + format_number(rad_to_deg(roll_amplitude)) + " deg (Ikeda linearisation)" +
                  tag(roll_amplitude == d.roll_amplitude));
    out.push_back("strip.kinematic_viscosity = " + format_number(kinematic_viscosity) + " m^2/s" +
                  tag(kinematic_viscosity == d.kinematic_viscosity));
  }
  out.push_back(bilge_keel ? "strip.bilge_keel = { length = " + format_number(bilge_keel->length) +
                                 " m, height = " + format_number(bilge_keel->height) + " m }"
                           : std::string("strip.bilge_keel = none [default]"));
  out.push_back("strip.segments = " + std::to_string(frank.segments) + " (Frank segments per half section)" +
                tag(frank.segments == d.frank.segments));
  out.push_back("strip.frequency_grid = " + std::to_string(frequency_grid) +
                (frequency_grid == 0 ? " (every distinct |omega_e| solved)" : " (log-spaced solve frequencies, interpolated)") +
                tag(frequency_grid == d.frequency_grid));
  return out;
}

StripOptions strip_options_from_case(const CaseTable& root) {
  StripOptions o;
  const auto t = root.get_optional_table("strip");
  if (!t) return o;
  t->reject_keys_outside(kStripKeys);
  if (auto n = t->get_optional_int("stations")) {
    if (*n < 3 || *n > 401) t->fail("stations", "must be between 3 and 401");
    o.stations = static_cast<int>(*n);
  }
  if (auto s = t->get_optional_string("station_spacing")) {
    if (*s == "uniform") o.spacing = StationSpacing::uniform;
    else if (*s == "cosine") o.spacing = StationSpacing::cosine;
    else t->fail("station_spacing", "use \"uniform\" or \"cosine\"" + choice_hint(*s, {"uniform", "cosine"}));
  }
  if (auto v = t->get_optional_string("variant")) {
    if (*v == "stf") o.variant = StripVariant::stf;
    else if (*v == "ordinary") o.variant = StripVariant::ordinary;
    else t->fail("variant", "use \"stf\" (Salvesen-Tuck-Faltinsen) or \"ordinary\" (Gerritsma-Beukelman)" +
                                choice_hint(*v, {"stf", "ordinary"}));
  }
  if (auto b = t->get_optional_bool("transom_terms")) o.transom_terms = *b;
  const bool has_fraction = t->has("roll_damping_fraction");
  if (auto m = t->get_optional_string("roll_damping")) {
    if (*m == "ikeda") o.roll_damping = RollDampingModel::ikeda;
    else if (*m == "fraction") o.roll_damping = RollDampingModel::fraction;
    else if (*m == "none") o.roll_damping = RollDampingModel::none;
    else t->fail("roll_damping", "use \"ikeda\", \"fraction\" (with roll_damping_fraction) or \"none\"" +
                                     choice_hint(*m, {"ikeda", "fraction", "none"}));
    if (has_fraction && o.roll_damping != RollDampingModel::fraction)
      t->fail("roll_damping_fraction", "given with roll_damping = \"" + *m + "\": use roll_damping = \"fraction\"");
  } else if (has_fraction) {
    o.roll_damping = RollDampingModel::fraction;
  }
  if (has_fraction) {
    const double f = t->get_double("roll_damping_fraction");
    if (!(f >= 0.0 && f < 1.0)) t->fail("roll_damping_fraction", "must lie in [0, 1) (a fraction of critical damping)");
    o.roll_damping_fraction = f;
  }
  if (t->has("bilge_keel")) {
    auto bk = t->get_optional_table("bilge_keel");
    if (!bk) t->fail("bilge_keel", "expected a table { length = ..., height = ... } (m)");
    bk->reject_keys_outside({"length", "height"});
    BilgeKeel keel;
    keel.length = bk->get_double("length");
    keel.height = bk->get_double("height");
    if (!(keel.length > 0.0)) bk->fail("length", "must be > 0 m");
    if (!(keel.height > 0.0)) bk->fail("height", "must be > 0 m");
    bk->reject_unknown_keys({"length", "height"});
    o.bilge_keel = keel;
  }
  if (auto a = t->get_optional_double("roll_amplitude_deg")) {
    if (!(*a > 0.0 && *a < 45.0)) t->fail("roll_amplitude_deg", "must lie in (0, 45) degrees");
    o.roll_amplitude = deg_to_rad(*a);
  }
  if (auto nu = t->get_optional_double("kinematic_viscosity")) {
    if (!(*nu > 0.0 && *nu < 1e-3)) t->fail("kinematic_viscosity", "must lie in (0, 1e-3) m^2/s");
    o.kinematic_viscosity = *nu;
  }
  if (auto n = t->get_optional_int("segments")) {
    if (*n < 4 || *n > 2000) t->fail("segments", "must be between 4 and 2000");
    o.frank.segments = static_cast<int>(*n);
  }
  if (auto n = t->get_optional_int("frequency_grid")) {
    if (*n != 0 && (*n < 8 || *n > 400)) t->fail("frequency_grid", "must be 0 (solve every |omega_e|) or between 8 and 400");
    o.frequency_grid = static_cast<int>(*n);
  }
  t->reject_unknown_keys(kStripKeys);
  o.validate();
  return o;
}

std::string StripSummary::message() const {
  std::ostringstream s;
  s << method << "; " << stations << " stations (" << degenerate_stations << " degenerate), "
    << section_frequencies << " distinct |omega_e|, " << section_solves << " section solves; transom terms "
    << (transom_terms ? "on" : "off") << " (aft-most wetted area " << format_number(transom_area)
    << " m^2); worst Frank condition " << format_number(worst_condition) << ".";
  for (const std::string& n : notes) s << "\nnote: " << n;
  for (const std::string& w : warnings) s << "\nwarning: " << w;
  return s.str();
}

// ------------------------------------------------------------------------------------------
// The driver
// ------------------------------------------------------------------------------------------
namespace {

// Sectional coefficients and potentials at w from those at the ascending frequencies
// `grid`: Lagrange cubic through the four nearest grid points in ln omega.
void interpolate_section(const std::vector<double>& grid, const std::vector<SectionHydrodynamics>& hs,
                         const std::vector<SectionPotentials>& ps, double w, SectionHydrodynamics& h,
                         SectionPotentials& pot) {
  const int n = static_cast<int>(grid.size());
  int i = static_cast<int>(std::upper_bound(grid.begin(), grid.end(), w) - grid.begin()) - 2;
  i = std::clamp(i, 0, n - 4);
  double c[4];
  const double lw = std::log(w);
  for (int a = 0; a < 4; ++a) {
    c[a] = 1.0;
    for (int b = 0; b < 4; ++b)
      if (b != a) c[a] *= (lw - std::log(grid[i + b])) / (std::log(grid[i + a]) - std::log(grid[i + b]));
  }
  h = SectionHydrodynamics{};
  h.omega = w;
  h.wave_number = hs[i].wave_number * (w / hs[i].omega) * (w / hs[i].omega);
  pot = SectionPotentials{};
  pot.omega = w;
  pot.radiation = Eigen::MatrixX3cd::Zero(ps[i].radiation.rows(), 3);
  pot.radiation_slope = Eigen::MatrixX3cd::Zero(ps[i].radiation.rows(), 3);
  for (int a = 0; a < 4; ++a) {
    const SectionHydrodynamics& q = hs[i + a];
    h.added_mass += c[a] * q.added_mass;
    h.damping += c[a] * q.damping;
    h.damping_far_field += c[a] * q.damping_far_field;
    h.wave_amplitude += c[a] * q.wave_amplitude;
    h.condition = std::max(h.condition, q.condition);
    if (ps[i + a].radiation.rows() == pot.radiation.rows()) pot.radiation += c[a] * ps[i + a].radiation;
    if (ps[i + a].radiation_slope.rows() == pot.radiation.rows()) pot.radiation_slope += c[a] * ps[i + a].radiation_slope;
  }
}

// The linearised viscous roll damping at every radiation entry (about G).
void add_roll_damping(StripResult& out, const offsets::Case& c, const StripOptions& options, const Matrix6d& mass,
                      const Matrix6d& restoring) {
  const offsets::Hydrostatics& h = *c.hydrostatics;
  RollDampingHull hull;
  hull.length = c.hull.lpp;
  hull.beam = h.bwl;
  hull.draft = h.draft;
  hull.block_coefficient = h.cb;
  hull.midship_coefficient = h.cm;
  hull.wetted_surface = h.wetted_surface;
  hull.cog_z = c.mass.cog.z();
  hull.rho = c.env.rho;
  hull.kinematic_viscosity = options.kinematic_viscosity;
  hull.bilge_keel = options.bilge_keel;
  for (const StationResult& st : out.stations)
    if (st.section.kind == SectionKind::surface_piercing)
      hull.sections.push_back({st.x, st.properties.beam, st.properties.draft, st.properties.area});
  const double c44 = restoring(3, 3), i44 = mass(3, 3);
  // Natural roll frequency and critical damping per speed (A44 at w_n, by iteration).
  std::map<double, double> critical_at_speed;
  for (const RollResonance& res : roll_resonances(out.results, c44, i44)) {
    critical_at_speed[res.speed] = res.critical;
    if (res.natural_frequency > 0.0)
      out.summary.notes.push_back("natural roll frequency at U = " + format_number(res.speed) + " m/s: " +
                                  format_number(res.natural_frequency) + " rad/s (T = " +
                                  format_number(2 * std::numbers::pi / res.natural_frequency) +
                                  " s), critical roll damping " + format_number(res.critical) + " N m s/rad");
  }
  std::vector<std::string> notes;
  for (const RadiationCoefficients& r : out.results.radiation) {
    RollDampingRecord rec;
    rec.speed = r.speed;
    rec.omega_e = r.omega_e;
    rec.wave = r.damping(3, 3);
    rec.critical = critical_at_speed[r.speed];
    if (options.roll_damping == RollDampingModel::ikeda) {
      rec.components = ikeda_roll_damping(hull, std::abs(r.omega_e), r.speed, options.roll_amplitude, &notes);
      rec.viscous = rec.components.total();
    } else if (options.roll_damping == RollDampingModel::fraction) {
      rec.viscous = options.roll_damping_fraction * rec.critical;
    }
    out.roll_damping.push_back(rec);
  }
  for (const std::string& n : notes) out.summary.notes.push_back(n);
  if (options.roll_damping == RollDampingModel::fraction && !(c44 > 0.0))
    out.summary.warnings.push_back("GM <= 0 (C44 = " + format_number(c44) +
                                   "): no natural roll frequency, roll_damping_fraction has no critical damping to scale");
  if (options.roll_damping == RollDampingModel::none)
    out.summary.warnings.push_back("roll_damping = \"none\": roll has only the wave (potential) damping; the roll peak is inviscid");
}

}  // namespace

StripResult solve_strip(const offsets::Case& c, const StripOptions& options) {
  options.validate();
  if (c.hull.stations.size() < 2 || !c.hydrostatics)
    throw InputError({c.file.string(), 0}, "hull", c.hull_kind,
                     "strip theory needs a hull given by stations (builtin, offsets or stl), not a panel mesh");
  c.require_kg();
  if (!c.env.deep_water())
    throw InputError(c.table.get_optional_table("environment")->where("depth"), "environment.depth", format_number(c.env.depth),
                     "strip theory here is deep-water only (the Frank solver has no finite-depth Green function)");
  if (c.conditions.omegas.empty())
    throw InputError({c.file.string(), 0}, "conditions", "", "no wave frequencies to compute");
  StripResult out;
  out.sea = c.sea;
  StripSummary& sum = out.summary;
  sum.echo = c.echo;
  for (const std::string& e : options.describe()) sum.echo.push_back(e);
  for (const std::string& w : c.warnings) sum.warnings.push_back(w);
  const Environment& env = c.env;
  const offsets::Hull& hull = c.hull;

  // ---- stations over the wetted extent ----
  int first = -1, last = -1;
  for (int i = 0; i < static_cast<int>(hull.stations.size()); ++i) {
    const offsets::Station w = offsets::wetted_part(hull.stations[i]);
    if (!w.empty() && offsets::section_properties(w).area > 0.0) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0) throw InputError({c.file.string(), 0}, "hull", hull.name, "no station of the hull is under water");
  // A dry neighbour bounds the wetted extent (the section shrinks to nothing toward it).
  double x_aft = hull.stations[std::max(0, first - 1)].x;
  const double x_fore = hull.stations[std::min<int>(static_cast<int>(hull.stations.size()) - 1, last + 1)].x;
  // A transom whose face is raked or rounded ends the wetted hull in a sliver (the DTMB 5415
  // model: the beam falls from 17 % of its maximum at the AP to 0 over the last 0.1 % of L),
  // and the section at the very end then has no area to give STF's transom terms. Just
  // forward of the end (0.2 % of the wetted length) a transom stern still has a sizeable
  // beam (DTMB 5415: 32 % of the largest), a pointed or rounded stern a small one (Wigley:
  // 1 %; even an elliptic waterline, beam ~ sqrt(1 - xi^2): 9 %). Above 20 % the aft end is
  // taken there, at the transom.
  {
    // The largest beam straight from the wetted station points (no Section needed: a bulb or
    // dome station need not be a valid Frank section); areas from the offsets hydrostatics.
    auto beam = [](const offsets::Station& w) {
      double b = 0.0;
      for (const Vector2d& p : w.points) b = std::max(b, 2.0 * p.x());
      return b;
    };
    auto area = [](const offsets::Station& w) { return offsets::section_properties(w).area; };
    double max_beam = 0.0;
    for (const offsets::Station& st : hull.stations) max_beam = std::max(max_beam, beam(offsets::wetted_part(st)));
    const double x_t = x_aft + 0.002 * (x_fore - x_aft);
    const offsets::Station end = offsets::wetted_part(offsets::section_at(hull, x_aft));
    const offsets::Station near = offsets::wetted_part(offsets::section_at(hull, x_t));
    if (beam(near) > 0.2 * max_beam && area(end) < 0.5 * area(near)) {
      char text[300];
      std::snprintf(text, sizeof text,
                    "raked transom: the wetted hull's last %.3g m (a sliver of section aft of x = %.5g m, where the "
                    "beam is still %.3g m) are left out; the transom is at x = %.5g m",
                    x_t - x_aft, x_t, beam(near), x_t);
      sum.notes.push_back(text);
      x_aft = x_t;
    }
  }
  const std::vector<double> xs = station_positions(x_aft, x_fore, options.stations, options.spacing);
  double max_area = 0.0;
  for (double x : xs) {
    StationResult st;
    st.x = x;
    const offsets::Station station = offsets::section_at(hull, x);
    const offsets::Station wet = offsets::wetted_part(station);
    st.section = section_from_station(wet, "station x = " + format_number(x) + " m");
    st.properties = section_properties(st.section);
    max_area = std::max(max_area, st.properties.area);
    if (st.section.kind == SectionKind::degenerate) ++sum.degenerate_stations;
    out.stations.push_back(std::move(st));
  }
  sum.stations = static_cast<int>(xs.size());
  sum.transom_area = out.stations.front().properties.area;
  const bool transom_stern = sum.transom_area > 1e-3 * max_area;
  sum.transom_terms = options.transom_terms.value_or(transom_stern);
  if (options.transom_terms && *options.transom_terms != transom_stern)
    sum.notes.push_back(std::string("transom terms ") + (sum.transom_terms ? "on" : "off") +
                        " by the case, although the aft-most wetted section " +
                        (transom_stern ? "is a transom" : "has (almost) no area"));
  if (out.stations.back().properties.area > 1e-3 * max_area)
    sum.notes.push_back("the fore-most wetted section has area " + format_number(out.stations.back().properties.area) +
                        " m^2 (a blunt bow): STF's end terms are taken at the aft end only");

  // ---- conditions and the distinct encounter frequencies ----
  const double lpp = hull.lpp;
  const double w_min = 1e-3 * std::sqrt(env.g / lpp);
  std::vector<WaveCondition> conditions;
  // Short-crested seas (cos^2s spreading) integrate over directions within 90 deg of the mean
  // heading: the RAOs are needed there too, so headings every 15 deg over [0, 180] are added
  // (the hull is port-starboard symmetric: |H(beta)| = |H(-beta)|).
  int added = 0;
  const std::vector<double> headings =
      c.sea ? headings_for_spreading(c.conditions.headings, *c.sea, &added) : c.conditions.headings;
  if (added > 0)
    sum.notes.push_back("cos^2s spreading: RAOs also computed at " + std::to_string(added) +
                        " headings of 0, 15, ..., 180 deg for the integral over directions (they are in the "
                        "result files)");
  for (double U : c.conditions.speeds)
    for (double beta : headings)
      for (double w : c.conditions.omegas) {
        const WaveCondition wc = wave_condition(U, beta, w, env);
        if (std::abs(wc.omega_e) < w_min) {
          sum.warnings.push_back("U = " + format_number(U) + " m/s, beta = " + format_number(rad_to_deg(beta)) +
                                 " deg, omega = " + format_number(w) + " rad/s: encounter frequency " +
                                 format_number(wc.omega_e) + " rad/s is ~0 (the waves travel with the ship): skipped");
          continue;
        }
        conditions.push_back(wc);
      }
  std::vector<double> abs_we;
  for (const WaveCondition& wc : conditions) abs_we.push_back(std::abs(wc.omega_e));
  out.section_frequencies = distinct(abs_we);
  sum.section_frequencies = static_cast<int>(out.section_frequencies.size());
  std::vector<int> cond_freq;
  for (const WaveCondition& wc : conditions) cond_freq.push_back(index_of(out.section_frequencies, std::abs(wc.omega_e)));
  std::vector<std::vector<int>> conds_at_freq(out.section_frequencies.size());
  for (std::size_t k = 0; k < conditions.size(); ++k) conds_at_freq[cond_freq[k]].push_back(static_cast<int>(k));

  // ---- sections: one Frank solve per station and |omega_e|, reused everywhere ----
  FrankOptions fo = options.frank;
  fo.roll_axis_z = 0.0;  // roll about the waterline: the strip integrals are about the origin
  fo.diffraction = false;
  fo.potentials = true;
  std::vector<std::vector<SectionalExcitation>> sectional(conditions.size(),
                                                          std::vector<SectionalExcitation>(xs.size()));
  // The frequencies actually solved: every distinct |omega_e|, or (frequency_grid = N and more
  // distinct values than N) N log-spaced frequencies over their range, the sectional
  // coefficients and potentials then interpolated to each |omega_e| (cubic in ln omega).
  const std::vector<double>& wanted = out.section_frequencies;
  std::vector<double> solved = wanted;
  const bool interpolate = options.frequency_grid > 0 && static_cast<int>(wanted.size()) > options.frequency_grid;
  if (interpolate) {
    solved.clear();
    const double lo = std::log(wanted.front()), hi = std::log(wanted.back());
    for (int g = 0; g < options.frequency_grid; ++g)
      solved.push_back(std::exp(lo + (hi - lo) * g / (options.frequency_grid - 1)));
    solved.front() = wanted.front();
    solved.back() = wanted.back();
    sum.notes.push_back("sections solved at " + std::to_string(solved.size()) + " frequencies log-spaced over |omega_e| = [" +
                        format_number(wanted.front()) + ", " + format_number(wanted.back()) + "] rad/s and interpolated "
                        "(cubic in ln omega) to the " + std::to_string(wanted.size()) + " distinct |omega_e| ([strip] frequency_grid)");
  }
  int quadratic_stations = 0;  // PotentialShape::automatic: the stations with a straight piece
  for (std::size_t i = 0; i < out.stations.size(); ++i) {
    StationResult& st = out.stations[i];
    const FrankSolver solver(st.section, fo);
    quadratic_stations += solver.quadratic_shape();
    st.summary.method = st.section.kind == SectionKind::degenerate ? "none (degenerate section)" : "Frank close-fit";
    std::vector<SectionHydrodynamics> hs;
    std::vector<SectionPotentials> ps;
    for (double w : solved) {
      SectionPotentials pot;
      hs.push_back(solver.solve(w, env, &pot));
      ps.push_back(std::move(pot));
      st.summary.worst_condition = std::max(st.summary.worst_condition, hs.back().condition);
      if (st.section.kind != SectionKind::degenerate) ++sum.section_solves;
    }
    for (std::size_t m = 0; m < wanted.size(); ++m) {
      SectionHydrodynamics h;
      SectionPotentials pot;
      if (!interpolate) {
        h = hs[m];
        pot = ps[m];
      } else {
        interpolate_section(solved, hs, ps, wanted[m], h, pot);
      }
      for (int k : conds_at_freq[m]) sectional[k][i] = sectional_excitation(solver, pot, conditions[k], env);
      st.hydrodynamics.push_back(std::move(h));
    }
    sum.worst_condition = std::max(sum.worst_condition, st.summary.worst_condition);
  }
  if (sum.worst_condition > 1e8)
    sum.warnings.push_back("a section system had condition number " + format_number(sum.worst_condition) +
                           " (> 1e8): sectional coefficients near an irregular frequency may be inaccurate");

  // ---- global coefficients about the origin, moved to G ----
  MethodResults& res = out.results;
  res.method = "strip";
  res.env = env;
  res.lpp = lpp;
  const Vector3d origin = Vector3d::Zero(), cog = c.mass.cog;
  std::vector<std::pair<double, double>> done;  // (U, omega_e) already assembled
  for (const WaveCondition& wc : conditions) {
    bool seen = false;
    for (const auto& d : done)
      if (d.first == wc.speed && std::abs(d.second - wc.omega_e) <= 1e-10 * std::abs(wc.omega_e)) seen = true;
    if (seen) continue;
    done.emplace_back(wc.speed, wc.omega_e);
    const int m = index_of(out.section_frequencies, std::abs(wc.omega_e));
    SectionalCoefficients s;
    s.omega_e = wc.omega_e;
    s.x = xs;
    for (const StationResult& st : out.stations) {
      s.added_mass.push_back(st.hydrodynamics[m].added_mass);
      s.damping.push_back(st.hydrodynamics[m].damping);
    }
    RadiationCoefficients r = strip_radiation(s, wc.speed, options.variant, sum.transom_terms);
    r.added_mass = move_reference_point(r.added_mass, origin, cog);
    r.damping = move_reference_point(r.damping, origin, cog);
    res.radiation.push_back(r);
  }
  // Froude-Krylov on the hull's own stations (those of the hydrostatics), diffraction on the strip stations.
  std::vector<double> x_hull;
  std::vector<std::vector<Vector2d>> hull_sections;
  for (const offsets::Station& st : hull.stations) {
    x_hull.push_back(st.x);
    hull_sections.push_back(offsets::wetted_part(st).points);
  }
  // The Froude-Krylov parts depend on (omega, beta) only: computed once for all speeds.
  std::vector<std::pair<std::pair<double, double>, std::vector<SectionalExcitation>>> fk_cache;
  for (std::size_t k = 0; k < conditions.size(); ++k) {
    const std::pair<double, double> key{conditions[k].omega, conditions[k].heading};
    const std::vector<SectionalExcitation>* fk = nullptr;
    for (const auto& entry : fk_cache)
      if (entry.first == key) fk = &entry.second;
    if (!fk) {
      std::vector<SectionalExcitation> values;
      for (const auto& hs : hull_sections) values.push_back(sectional_froude_krylov(hs, conditions[k], env));
      fk_cache.emplace_back(key, std::move(values));
      fk = &fk_cache.back().second;
    }
    ExcitingForce f = strip_excitation(x_hull, *fk, xs, sectional[k], conditions[k], options.variant, sum.transom_terms);
    f.froude_krylov = move_reference_point(f.froude_krylov, origin, cog);
    f.diffraction = move_reference_point(f.diffraction, origin, cog);
    res.excitation.push_back(f);
  }

  // ---- motions: M from [mass], C from the hydrostatics, B + viscous roll damping ----
  const Matrix6d mass = mass_matrix(c.mass);
  const Matrix6d restoring = offsets::restoring_matrix(*c.hydrostatics, cog);
  for (const std::string& w : stability_warnings(restoring, c.mass.mass, c.env.g)) sum.warnings.push_back(w);
  add_roll_damping(out, c, options, mass, restoring);
  // The viscous roll damping belongs to each (U, omega_e) entry: Ikeda's depends on both.
  for (std::size_t r = 0; r < res.radiation.size(); ++r) res.radiation[r].viscous_damping(3, 3) = out.roll_damping[r].viscous;
  compute_motions(res, mass, restoring);
  for (const MotionResponse& m : res.motions)
    if (!m.summary.usable)
      sum.warnings.push_back("motion solve at U = " + format_number(m.speed) + " m/s, omega = " + format_number(m.omega) +
                             " rad/s: " + m.summary.message);

  // ---- points and irregular seas ----
  out.points = point_responses(res, c.points, cog);
  if (c.sea) {
    out.spectral = spectral_responses(out, *c.sea);
    const std::string coverage = spectrum_coverage_warning(out.spectral);
    if (!coverage.empty()) sum.warnings.push_back(coverage);
  }

  std::ostringstream method;
  method << (options.variant == StripVariant::stf ? "Salvesen-Tuck-Faltinsen" : "ordinary (Gerritsma-Beukelman)")
         << " strip theory, " << sum.stations << " " << spacing_name(options.spacing) << " stations over x = ["
         << format_number(x_aft) << ", " << format_number(x_fore) << "] m, Frank close-fit " << fo.segments
         << " segments per half section (potential quadratic on the segments of " << quadratic_stations << " of "
         << out.stations.size() << " stations, constant on the rest), roll damping " << damping_name(options.roll_damping);
  sum.method = method.str();
  if (!sum.warnings.empty()) sum.status = StripSummary::Status::warning;
  return out;
}

}  // namespace seakeep::strip
