// The case-file contract of issue 2: keys, defaults, relative paths, and every bad input
// named with file, line and value.
#include "seakeep/offsets/case.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "input_error.hpp"
#include "seakeep/common/errors.hpp"
#include "seakeep/offsets/stl.hpp"

using namespace seakeep;
using namespace seakeep::offsets;

namespace {

std::filesystem::path test_dir() {
  const auto dir = std::filesystem::path(SEAKEEP_TEST_OUTPUT_DIR) / "case";
  std::filesystem::create_directories(dir);
  return dir;
}

const std::string kWigley = R"([hull]
builtin = "wigley"
length = 3.0
beam = 0.3
depth = 0.25
wigley_c = [0.2, 0.0, 1.0]
draft = 0.1875

[mass]
kg = 0.12
kxx = 0.105
kyy = 0.75
kzz = 0.75

[environment]
rho = 1000.0
g = 9.81
depth = "inf"

[conditions]
froude = [0.0, 0.2]
headings_deg = [180.0]
omega_rad_s = [1.0, 2.0]
)";

std::string error_of(const std::string& text, const std::string& name = "case.toml") {
  return seakeep::test::input_error_message([&] { read_case_string(text, name); });
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST(Case, ReadsTheIssueSchema) {
  const Case c = read_case_string(kWigley);
  EXPECT_EQ(c.hull_kind, "wigley");
  EXPECT_DOUBLE_EQ(c.hull.lpp, 3.0);  // defaults to length for builtins
  EXPECT_DOUBLE_EQ(c.hull.draft, 0.1875);
  EXPECT_EQ(c.hull.stations.size(), 41u);
  EXPECT_DOUBLE_EQ(c.env.rho, 1000.0);
  EXPECT_TRUE(c.env.deep_water());
  ASSERT_TRUE(c.hydrostatics);
  EXPECT_NEAR(c.mass.mass, c.hydrostatics->displacement, 1e-12);  // default: displaced mass
  EXPECT_NEAR(c.mass.cog.x(), c.hydrostatics->lcb, 1e-12);        // default: LCB
  EXPECT_NEAR(c.mass.cog.z(), 0.12 - 0.1875, 1e-15);               // KG above baseline -> ship frame
  EXPECT_TRUE(c.kg_given);
  EXPECT_DOUBLE_EQ(c.mass.radii_of_gyration.y(), 0.75);
  ASSERT_EQ(c.conditions.speeds.size(), 2u);
  EXPECT_NEAR(c.conditions.speeds[1], 0.2 * std::sqrt(9.81 * 3.0), 1e-12);
  EXPECT_NEAR(c.conditions.headings[0], std::numbers::pi, 1e-15);
  EXPECT_EQ(c.conditions.omegas, (std::vector<double>{1.0, 2.0}));
  EXPECT_TRUE(c.warnings.empty());
}

TEST(Case, DefaultsAndWavelengthRanges) {
  const std::string text = "[hull]\nbuiltin = \"box\"\nlength = 200\nbeam = 30\ndepth = 30\ndraft = 15\n"
                           "[conditions]\nspeed_m_s = [0, 5]\nwavelength_over_lpp = { min = 0.5, max = 2.0, n = 4 }\n";
  const Case c = read_case_string(text);
  EXPECT_FALSE(c.kg_given);
  EXPECT_THROW(c.require_kg(), InputError);
  EXPECT_NEAR(c.mass.radii_of_gyration.x(), 0.35 * 30, 1e-12);
  EXPECT_NEAR(c.mass.radii_of_gyration.y(), 0.25 * 200, 1e-12);
  ASSERT_EQ(c.conditions.omegas.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const double ratio = 2.0 - 0.5 * static_cast<double>(i);  // ascending omega
    EXPECT_NEAR(wavelength(c.conditions.omegas[i], c.env) / 200.0, ratio, 1e-12);
  }
  EXPECT_EQ(c.conditions.speeds, (std::vector<double>{0.0, 5.0}));
  const Case d = read_case_string("[hull]\nbuiltin = \"box\"\nlength = 200\nbeam = 30\ndepth = 30\ndraft = 15\n");
  EXPECT_EQ(d.conditions.omegas.size(), 26u);  // lambda/L 0.5 .. 3
  EXPECT_EQ(d.conditions.speeds, (std::vector<double>{0.0}));
  // finite depth: lambda/L converted with the finite-depth dispersion relation
  const Case e = read_case_string(text + "[environment]\ndepth = 20.0\n");
  EXPECT_NEAR(wavelength(e.conditions.omegas[0], e.env) / 200.0, 2.0, 1e-12);
  EXPECT_LT(e.conditions.omegas[0], c.conditions.omegas[0]);
}

TEST(Case, OffsetsAndStlPathsAreRelativeToTheCaseFile) {
  const auto dir = test_dir() / "rel";
  std::filesystem::create_directories(dir / "hulls");
  write_offsets_csv(dir / "hulls" / "box.csv", box_barge(50, 10, 3, 6, 5));
  std::ofstream(dir / "offsets.toml") << "[hull]\noffsets = \"hulls/box.csv\"\nlpp = 50\ndraft = 3\n";
  const Case c = read_case(dir / "offsets.toml");
  EXPECT_EQ(c.hull_kind, "offsets");
  EXPECT_NEAR(c.hydrostatics->volume, 50 * 10 * 3, 1e-9);
  // an STL written by the project itself (a box), sliced into 11 stations
  StlMesh mesh;
  const double L = 50, B = 10, D = 6;
  auto quad = [&](Vector3d a, Vector3d b, Vector3d q, Vector3d d) {
    mesh.triangles.push_back({a, b, q});
    mesh.triangles.push_back({a, q, d});
  };
  const double hb = B / 2;
  quad({0, -hb, 0}, {L, -hb, 0}, {L, hb, 0}, {0, hb, 0});  // bottom
  quad({0, -hb, D}, {0, hb, D}, {L, hb, D}, {L, -hb, D});  // deck
  quad({0, hb, 0}, {L, hb, 0}, {L, hb, D}, {0, hb, D});    // port
  quad({0, -hb, 0}, {0, -hb, D}, {L, -hb, D}, {L, -hb, 0});  // starboard
  quad({0, -hb, 0}, {0, hb, 0}, {0, hb, D}, {0, -hb, D});  // aft end
  quad({L, -hb, 0}, {L, -hb, D}, {L, hb, D}, {L, hb, 0});  // fore end
  write_stl(dir / "hulls" / "box.stl", mesh);
  std::ofstream(dir / "stl.toml") << "[hull]\nstl = \"hulls/box.stl\"\nlpp = 50\ndraft = 3\nstations = 11\n";
  const Case s = read_case(dir / "stl.toml");
  EXPECT_EQ(s.hull.stations.size(), 11u);
  EXPECT_NEAR(s.hydrostatics->volume / (L * B * 3), 1.0, 1e-6);
  // scaled: a 1:10 model of the same file
  std::ofstream(dir / "stl_model.toml") << "[hull]\nstl = \"hulls/box.stl\"\nstl_scale = 0.1\nlpp = 5\ndraft = 0.3\n";
  EXPECT_NEAR(read_case(dir / "stl_model.toml").hydrostatics->volume / (5 * 1 * 0.3), 1.0, 1e-6);
}

// The bad inputs of issue 2: each gives an InputError naming file, line and value.
TEST(Case, BadInputs) {
  struct Bad {
    std::string text;
    const char* location;
    const char* message;
  };
  const Bad cases[] = {
      {replace(kWigley, "draft = 0.1875", "darft = 0.1875"), "case.toml:7", "did you mean 'draft'"},
      {replace(kWigley, "draft = 0.1875\n", ""), "hull.draft", "missing required key"},
      {replace(kWigley, "length = 3.0", "length = 0.0"), "case.toml:3: hull.length = 0", "must be positive"},
      {replace(kWigley, "beam = 0.3", "beam = -0.3"), "case.toml:4: hull.beam = -0.3", "must be positive"},
      {replace(kWigley, "draft = 0.1875", "draft = -1"), "case.toml:7: hull.draft = -1", "must be positive"},
      {replace(kWigley, "draft = 0.1875", "draft = 0.3"), "case.toml:7: hull.draft = 0.3", "above the deck"},
      {replace(kWigley, "[mass]\n", "[mass]\nmass = 0\n"), "mass.mass = 0", "must be positive"},
      {replace(kWigley, "rho = 1000.0", "rho = -1000.0"), "case.toml:16: environment.rho = -1000", "must be positive"},
      {replace(kWigley, "g = 9.81", "g = 0"), "case.toml:17: environment.g = 0", "must be positive"},
      {replace(kWigley, "depth = \"inf\"", "depth = 0"), "environment.depth = 0", "must be a positive depth"},
      {replace(kWigley, "depth = \"inf\"", "depth = \"deep\""), "environment.depth = \"deep\"", "\"inf\""},
      {replace(kWigley, "depth = \"inf\"", "depth = 0.15"), "case.toml:18: environment.depth = 0.15", "sea floor must be below the hull"},
      {replace(kWigley, "omega_rad_s = [1.0, 2.0]", "omega_rad_s = [1.0, 0.0]"), "case.toml:23", "must be > 0"},
      {replace(kWigley, "omega_rad_s = [1.0, 2.0]", "omega_rad_s = [1.0, -2.0]"), "conditions.omega_rad_s", "must be > 0"},
      {replace(kWigley, "omega_rad_s = [1.0, 2.0]", "omega_rad_s = [1.0, nan]"), "case.toml:23", "NaN or inf"},
      {replace(kWigley, "froude = [0.0, 0.2]", "froude = [0.0, 0.2]\nspeed_m_s = [1.0]"), "speed_m_s", "not both"},
      {replace(kWigley, "builtin = \"wigley\"", "builtin = \"wigly\""), "case.toml:2", "did you mean \"wigley\""},
      {replace(kWigley, "[mass]\n", "[mass]\nkgg = 1\n"), "mass.kgg", "did you mean 'kg'"},
      {replace(kWigley, "[conditions]", "[condition]"), "condition", "did you mean 'conditions'"},
      {replace(kWigley, "length = 3.0", "length = \"long\""), "hull.length = \"long\"", "expected a number"},
      {replace(kWigley, "wigley_c = [0.2, 0.0, 1.0]", "wigley_c = [0.2, 0.0]"), "hull.wigley_c", "three coefficients"},
      {replace(kWigley, "builtin = \"wigley\"", "builtin = \"wigley\"\nstl = \"x.stl\""), "hull", "only one of"},
      {"[mass]\nkg = 1\n", "case.toml", "missing required table [hull]"},
      {replace(kWigley, "[environment]", "[environment]\nrho2 = 1"), "environment.rho2", "unknown key"},
      {"[hull]\noffsets = \"/no/such/hull.csv\"\nlpp = 10\ndraft = 1\n", "/no/such/hull.csv", "missing or unreadable"},
      {"[hull]\nstl = \"/no/such/hull.stl\"\nlpp = 10\ndraft = 1\n", "/no/such/hull.stl", "missing or unreadable"},
      {"[hull]\nstl = \"/no/such/hull.stl\"\nlpp = 10\ndraft = 1\n", "case.toml:2: hull.stl", "no such file"},
      {"[hull]\nmesh = \"/no/such/body.gdf\"\n", "case.toml:2: hull.mesh", "no such file"},
      {"[hull]\noffsets = \"x.csv\"\ndraft = 1\n", "hull.lpp", "missing required key"},
      {"[hull\nbuiltin = \"box\"\n", "case.toml:1", "TOML syntax error"},
      // Values a fuzz of the case keys found to give NaN results, a crash or a hang (they
      // overflow or underflow the products the solvers form):
      {replace(kWigley, "rho = 1000.0", "rho = 1e-300"), "case.toml:16: environment.rho = 1e-300", "must lie within 0.001 and 1e+05 kg/m^3"},
      {replace(kWigley, "g = 9.81", "g = 1e308"), "case.toml:17: environment.g = 1e+308", "must lie within 0.001 and 1000 m/s^2"},
      {replace(kWigley, "beam = 0.3", "beam = 1e-300"), "case.toml:4: hull.beam = 1e-300", "1e-4 and 1e4 times the length"},
      {replace(kWigley, "kg = 0.12", "kg = 1e308"), "case.toml:10: mass.kg = 1e+308", "times the hull's size"},
      {replace(kWigley, "kxx = 0.105", "kxx = 1e308"), "case.toml:11: mass.kxx = 1e+308", "times the hull's size"},
      {replace(kWigley, "[mass]\n", "[mass]\nmass = 1e308\n"), "mass.mass = 1e+308", "times the displacement"},
      {replace(kWigley, "headings_deg = [180.0]", "headings_deg = nan"), "case.toml:22: conditions.headings_deg", "NaN or inf"},
      {replace(kWigley, "headings_deg = [180.0]", "headings_deg = [180.0, 1e308]"), "conditions.headings_deg", "within -360..360"},
  };
  for (const Bad& b : cases) {
    const std::string m = error_of(b.text);
    EXPECT_NE(m.find(b.location), std::string::npos) << "expected '" << b.location << "' in: " << m;
    EXPECT_NE(m.find(b.message), std::string::npos) << "expected '" << b.message << "' in: " << m;
  }
}

TEST(Case, SeaStateAndPoints) {
  const Case c = read_case_string(kWigley + "[sea]\nspectrum = \"jonswap\"\nhs = 0.05\ntp = 1.4\ngamma = 3.3\n"
                                            "spreading_s = 0\n[[points]]\nname = \"bow\"\nx = 1.5\ny = 0.0\n"
                                            "z = 0.25\n[[points]]\nname = \"stern\"\nx = -1.5\ny = 0.1\nz = 0.0\n");
  ASSERT_TRUE(c.sea);
  EXPECT_EQ(c.sea->kind, SpectrumKind::jonswap);
  EXPECT_DOUBLE_EQ(c.sea->hs, 0.05);
  EXPECT_DOUBLE_EQ(c.sea->spreading_s, 0.0);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[0].name, "bow");
  EXPECT_NEAR(c.points[0].position.z(), 0.25 - 0.1875, 1e-15);  // above baseline -> ship frame
  EXPECT_NEAR(c.points[1].position.y(), 0.1, 1e-15);
  const std::string typo = error_of(kWigley + "[sea]\nspectrum = \"jonswop\"\nhs = 1\ntp = 8\n");
  EXPECT_NE(typo.find("did you mean \"jonswap\""), std::string::npos) << typo;
  EXPECT_NE(error_of(kWigley + "[sea]\nspectrum = \"bretschneider\"\nhs = 1\ntp = 8\ngamma = 2\n").find("for the JONSWAP spectrum only"),
            std::string::npos);
  EXPECT_NE(error_of(kWigley + "[sea]\nspectrum = \"jonswap\"\nhs = -1\ntp = 8\n").find("sea.hs = -1"), std::string::npos);
  EXPECT_NE(error_of(kWigley + "[[points]]\nname = \"a\"\nx = 1\ny = 0\n").find("points[0].z"), std::string::npos);
  EXPECT_NE(error_of(kWigley + "[[points]]\nname = \"a\"\nx = 1\ny = 0\nz = 0\nw = 2\n").find("unknown key"),
            std::string::npos);
}

TEST(Case, WarnsWhenTheHullIsNotInEquilibrium) {
  const Case c = read_case_string(replace(kWigley, "[mass]\n", "[mass]\nmass = 50.0\nlcg = 0.3\n"));
  ASSERT_EQ(c.warnings.size(), 2u);
  EXPECT_NE(c.warnings[0].find("not in equilibrium"), std::string::npos);
  EXPECT_NE(c.warnings[1].find("would trim"), std::string::npos);
}
