#include "seakeep/panel3d/case.hpp"

#include <cmath>
#include <cstdio>

#include "seakeep/common/errors.hpp"
#include "seakeep/common/motion.hpp"
#include "seakeep/offsets/hydrostatics.hpp"

namespace seakeep::panel3d {

const std::vector<std::string>& panel_keys() {
  static const std::vector<std::string> keys = {"panels", "longitudinal", "girthwise", "spacing", "lid",
                                                "symmetry", "threads", "solver", "roll_damping_fraction"};
  return keys;
}

PanelCase read_panel_case(const offsets::Case& c) {
  PanelCase pc;
  const auto table = c.table.get_optional_table("panel");
  auto echo = [&](const std::string& key, const std::string& value, bool defaulted) {
    pc.echo.push_back("panel." + key + " = " + value + (defaulted ? " [default]" : ""));
  };
  MeshOptions& m = pc.mesh_options;
  PanelOptions& o = pc.options;
  if (table) {
    if (auto n = table->get_optional_int("panels")) {
      if (*n < 8 || *n > 200000) table->fail("panels", "expected a panel count between 8 and 200000");
      m.target_panels = static_cast<int>(*n);
    }
    const auto nl = table->get_optional_int("longitudinal"), ng = table->get_optional_int("girthwise");
    if (nl.has_value() != ng.has_value())
      table->fail(nl ? "longitudinal" : "girthwise", "give both longitudinal and girthwise, or neither");
    if (nl) {
      if (*nl < 2 || *nl > 2000) table->fail("longitudinal", "expected 2 to 2000 panels");
      if (*ng < 2 || *ng > 2000) table->fail("girthwise", "expected 2 to 2000 panels");
      m.longitudinal = static_cast<int>(*nl);
      m.girthwise = static_cast<int>(*ng);
    }
    if (auto s = table->get_optional_string("spacing")) {
      if (*s != "cosine" && *s != "uniform") table->fail("spacing", "use \"cosine\" or \"uniform\"");
      m.cosine_spacing = *s == "cosine";
    }
    if (auto lid = table->get_optional_bool("lid")) m.lid = o.lid = *lid;
    if (auto sym = table->get_optional_bool("symmetry")) m.symmetry = *sym;
    if (auto t = table->get_optional_int("threads")) {
      if (*t < 0 || *t > 256) table->fail("threads", "expected 0 (all cores) to 256");
      o.threads = static_cast<int>(*t);
    }
    if (auto s = table->get_optional_string("solver")) {
      if (*s != "lapack" && *s != "eigen") table->fail("solver", "use \"lapack\" or \"eigen\"");
      o.use_lapack = *s == "lapack";
    }
    if (auto f = table->get_optional_double("roll_damping_fraction")) {
      if (!(*f >= 0.0 && *f < 1.0)) table->fail("roll_damping_fraction", "must lie in [0, 1) (a fraction of critical damping)");
      pc.roll_damping_fraction = *f;
    }
    table->reject_unknown_keys(panel_keys());
  }
  const bool has = table.has_value();
  echo("panels", std::to_string(m.target_panels), !(has && table->has("panels")));
  if (m.longitudinal) echo("longitudinal x girthwise", std::to_string(m.longitudinal) + " x " + std::to_string(m.girthwise), false);
  echo("spacing", m.cosine_spacing ? "cosine" : "uniform", !(has && table->has("spacing")));
  echo("lid", o.lid ? "true" : "false", !(has && table->has("lid")));
  echo("symmetry", m.symmetry ? "true" : "false", !(has && table->has("symmetry")));
  echo("solver", o.use_lapack ? "lapack" : "eigen", !(has && table->has("solver")));
  echo("roll_damping_fraction",
       format_number(pc.roll_damping_fraction) + (pc.roll_damping_fraction > 0 ? " of critical" : " (inviscid roll)"),
       !(has && table->has("roll_damping_fraction")));

  PanelInput& in = pc.input;
  in.env = c.env;
  in.speeds = c.conditions.speeds;
  in.headings = c.conditions.headings;
  in.omegas = c.conditions.omegas;
  pc.mass = c.mass;
  if (c.hull_kind == "mesh") {
    in.mesh = read_mesh(*c.mesh_file, &pc.warnings);
    if (!m.symmetry) {
      in.mesh.panels = in.mesh.full_panels();
      in.mesh.lid = in.mesh.full_lid();
      in.mesh.symmetric_x = in.mesh.symmetric_y = false;
    } else {
      // Use the planes the mesh has but its file did not declare.
      const MeshHydrostatics h0 = mesh_hydrostatics(in.mesh);
      const double tolerance = 1e-6 * std::max(1.0, h0.x_max - h0.x_min);
      if (!in.mesh.symmetric_y) use_port_symmetry(in.mesh, tolerance, &pc.warnings);  // tries x = 0 too
      else if (!in.mesh.symmetric_x) use_fore_aft_symmetry(in.mesh, tolerance, &pc.warnings);
    }
    const MeshHydrostatics h = mesh_hydrostatics(in.mesh);
    c.require_mass_near(c.env.rho * h.volume);  // as the offsets reader does with its hydrostatics
    const SourceLocation where = c.table.get_optional_table("hull")->where("draft");
    if (c.mesh_draft && std::abs(*c.mesh_draft - h.draft) > 1e-3 * std::max(h.draft, 1e-9))
      throw InputError(where, "hull.draft", format_number(*c.mesh_draft),
                       "the mesh's lowest point is " + format_number(h.draft) + " m below z = 0");
    c.require_depth_below(h.draft);
    // case.cpp placed G with the baseline at -draft (0 when draft was not given): the
    // baseline of a mesh hull is its lowest point.
    if (!c.mesh_draft) pc.mass.cog.z() -= h.draft;
    if (o.lid && in.mesh.lid.empty()) {
      // Spacing: the mean panel size.
      double area = 0.0;
      for (const Panel& p : in.mesh.panels) area += p.area;
      add_lid(in.mesh, std::sqrt(area / in.mesh.panels.size()));
      if (in.mesh.lid.empty()) pc.warnings.push_back("no interior waterplane found for the lid: lid off");
    }
    if (in.mesh.lid.empty()) o.lid = false;
    in.lpp = c.hull.lpp > 0 ? c.hull.lpp : h.lwl;
  } else {
    in.mesh = mesh_hull(c.hull, m);
    in.lpp = c.hull.lpp;
  }
  if (!o.lid) in.mesh.lid.clear();
  pc.hydrostatics = mesh_hydrostatics(in.mesh);
  in.cog = pc.mass.cog;
  pc.restoring = offsets::restoring_matrix(to_hydrostatics(pc.hydrostatics, c.env, in.lpp), pc.mass.cog);
  if (c.kg_given)
    for (const std::string& w : stability_warnings(pc.restoring, pc.mass.mass, c.env.g)) pc.warnings.push_back(w);
  if (c.hydrostatics) {
    const double dv = std::abs(pc.hydrostatics.volume - c.hydrostatics->volume) / c.hydrostatics->volume;
    if (dv > 0.005) {
      char text[120];
      std::snprintf(text, sizeof text, "the mesh volume differs from the offsets hydrostatics by %.2f %%: refine the mesh",
                    100 * dv);
      pc.warnings.push_back(text);
    }
  }
  if (in.omegas.empty())
    throw InputError({c.file.string(), 0}, "conditions.omega_rad_s", "",
                     "no wave frequencies: give [conditions] omega_rad_s (or [hull] lpp with wavelength_over_lpp)");
  pc.echo.push_back("panel.mesh = " + std::to_string(in.mesh.full_count()) + " panels (" +
                    std::to_string(in.mesh.panels.size()) + " stored, symmetry " +
                    (in.mesh.symmetric_y ? (in.mesh.symmetric_x ? "y = 0 and x = 0" : "y = 0") : "none") +
                    "), lid " + std::to_string(in.mesh.full_lid().size()) + " cells");
  return pc;
}

}  // namespace seakeep::panel3d
