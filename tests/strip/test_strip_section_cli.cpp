// `seakeep section` as a user runs it: a section file and a case station, both methods,
// the columns of section_coefficients.csv, and bad sections -> exit 3 with file and line.
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_run.hpp"
#include "numeric_table.hpp"

namespace {

std::filesystem::path dir() {
  const auto d = std::filesystem::path(SEAKEEP_TEST_OUTPUT_DIR) / "section_cli";
  std::filesystem::create_directories(d);
  return d;
}

// `seakeep section ARGUMENTS`
seakeep::test::CliRun run(const std::string& arguments) {
  return seakeep::test::run_seakeep("section " + arguments, dir());
}

std::string write(const std::string& name, const std::string& text) {
  const auto p = dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

// The rows of section_coefficients.csv; its header (the column contract) is checked.
std::vector<std::vector<double>> coefficient_rows(const std::filesystem::path& file) {
  return seakeep::test::numeric_table(file, {"omega_rad_s", "xi", "a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24",
                                             "a22_nd", "b22_nd", "a33_nd", "b33_nd", "a44_nd", "b44_nd"});
}

const std::string kExamples = std::string(SEAKEEP_SOURCE_DIR) + "/examples/sections/";

}  // namespace

TEST(SectionCli, WritesTheCoefficientTable) {
  const auto out = dir() / "semicircle";
  const seakeep::test::CliRun r = run(kExamples + "semicircle_r1.csv --nondim-range 0.1 2 5 --no-plots --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = coefficient_rows(out / "section_coefficients.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_NEAR(rows.front()[1], 0.1, 1e-12);
  EXPECT_NEAR(rows.back()[1], 2.0, 1e-12);
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 16u);
    EXPECT_NEAR(row[1], row[0] * row[0] * 2.0 / (2.0 * 9.81), 1e-9);          // xi = omega^2 B / 2g, B = 2 m
    EXPECT_NEAR(row[12], row[4] / (1025.0 * std::acos(-1.0) / 2.0), 2e-4 * row[12]);  // a33_nd = a33/(rho A)
    EXPECT_GT(row[3], 0.0);
    EXPECT_GT(row[5], 0.0);
  }
  // Ursell's heave at KR = xi = 0.1 (R = 1: xi = omega^2 R/g): a33* = 1.4096, b33* = 0.5487.
  EXPECT_NEAR(rows.front()[12], 1.4095, 0.003);
  EXPECT_NEAR(rows.front()[13], 0.5487, 0.003);
  std::ifstream csv(out / "section_coefficients.csv");
  const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("rho=1025 kg/m^3, g=9.81 m/s^2, depth=inf"), std::string::npos);
  EXPECT_NE(text.find("irregular frequencies: removed"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out / "section_contour.csv"));
}

TEST(SectionCli, LewisMethodAgreesWithFrankOnASemicircle) {
  const auto a = dir() / "frank", b = dir() / "lewis";
  ASSERT_EQ(run(kExamples + "semicircle_r1.csv --omega-rad-s 1,2,3 --no-plots --out " + a.string()).code, 0);
  const seakeep::test::CliRun r = run(kExamples + "semicircle_r1.csv --omega-rad-s 1,2,3 --method lewis --no-plots --out " + b.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto fa = coefficient_rows(a / "section_coefficients.csv"), fb = coefficient_rows(b / "section_coefficients.csv");
  ASSERT_EQ(fa.size(), 3u);
  ASSERT_EQ(fb.size(), 3u);
  for (int i = 0; i < 3; ++i)
    for (int c : {2, 3, 4, 5}) EXPECT_NEAR(fb[i][c] / fa[i][c], 1.0, 0.005) << "row " << i << " column " << c;
}

// --shape quadratic: the rectangle B/T = 2's roll damping at 32 segments within 0.1 % of
// 256 constant segments (themselves ~0.02 % high; the quadratic shape's own error at 32 is
// 0.02-0.03 %, the constant shape's ~1 %: docs/frank.md), and the method line says which
// shape ran. The default (automatic) is the quadratic shape on this all-straight contour.
TEST(SectionCli, QuadraticShapeOnTheRectangle) {
  const std::string rect = kExamples + "rectangle_b2_t1.csv --omega-rad-s 2.8,3.9 --no-plots";
  const auto q = dir() / "quadratic", c = dir() / "constant", fine = dir() / "constant256", a = dir() / "automatic";
  const seakeep::test::CliRun r = run(rect + " --shape quadratic --out " + q.string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(run(rect + " --shape constant --out " + c.string()).code, 0);
  ASSERT_EQ(run(rect + " --shape constant --segments 256 --out " + fine.string()).code, 0);
  ASSERT_EQ(run(rect + " --out " + a.string()).code, 0);
  EXPECT_EQ(coefficient_rows(a / "section_coefficients.csv"), coefficient_rows(q / "section_coefficients.csv"));
  {
    std::ifstream csv(a / "section_coefficients.csv");
    const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("quadratic on each segment (automatic"), std::string::npos) << text;
  }
  const auto rq = coefficient_rows(q / "section_coefficients.csv"), rc = coefficient_rows(c / "section_coefficients.csv"),
             rf = coefficient_rows(fine / "section_coefficients.csv");
  ASSERT_EQ(rq.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const double eq = rq[i][7] / rf[i][7] - 1.0, ec = rc[i][7] / rf[i][7] - 1.0;
    std::printf("  rectangle b44 at omega %.1f rad/s, 32 segments vs 256 constant: quadratic %+.3f %%, constant %+.3f %%\n",
                rq[i][0], 100 * eq, 100 * ec);
    EXPECT_LT(std::abs(eq), 1e-3);
    EXPECT_GT(std::abs(ec), 5.0 * std::abs(eq));
  }
  std::ifstream csv(q / "section_coefficients.csv");
  const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("quadratic on each segment"), std::string::npos) << text;
  const auto out = (dir() / "bad_shape").string();
  EXPECT_EQ(run(rect + " --shape linear --out " + out).code, 2);
  EXPECT_EQ(run(rect + " --shape quadratic --method lewis --out " + out).code, 2);
}

TEST(SectionCli, CaseStationAndOptions) {
  const std::string toml = write("box.toml", "[hull]\nbuiltin = \"box\"\nlength = 50\nbeam = 10\ndepth = 8\ndraft = 5\n"
                                             "[environment]\nrho = 1000\n[conditions]\nomega_rad_s = [0.5, 1.0]\n");
  const auto out = dir() / "station";
  const seakeep::test::CliRun r = run(toml + " --station 0 --segments 40 --no-plots --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = coefficient_rows(out / "section_coefficients.csv");
  ASSERT_EQ(rows.size(), 2u);  // the case's frequencies
  EXPECT_NEAR(rows[1][0], 1.0, 1e-12);
  std::ifstream csv(out / "section_coefficients.csv");
  const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("rho=1000"), std::string::npos);
  EXPECT_NE(text.find("B = 10 m, T = 5 m, A = 50 m^2"), std::string::npos) << text;
  EXPECT_NE(text.find("40 segments"), std::string::npos);
  EXPECT_EQ(run(toml + " --station 99 --out " + out.string()).code, 3);  // outside the hull
  EXPECT_EQ(run(toml + " --out " + out.string()).code, 2);               // no --station
}

TEST(SectionCli, BadSectionsAndArgumentsAreReported) {
  const auto out = (dir() / "bad").string();
  struct Bad {
    const char* file;
    const char* text;
    const char* expect;
  };
  for (const Bad& b : {Bad{"crossing.csv", "y_m,z_m\n0,-2\n2,-1\n2,-2\n0.5,-0.5\n1,0\n", "crosses itself"},
                       Bad{"below.csv", "y_m,z_m\n0,-1\n1,-1.5\n1,0\n", ":3: point 2"},
                       Bad{"zero_draft.csv", "y_m,z_m\n0,0\n1,0\n", "zero draft"},
                       Bad{"text.csv", "y_m,z_m\n0,-1\nx,0\n", "not a number"},
                       // found by fuzzing: NaN coefficients with exit 0, a crash
                       Bad{"tiny.csv", "y_m,z_m\n0,-1e-150\n1e-150,-1e-150\n1e-150,0\n", ":2: z_m = -1e-150: the section's size"},
                       Bad{"huge.csv", "y_m,z_m\n0,-1e150\n2e150,-1e150\n2e150,0\n", ":3: y_m = 2e150: the section's size"}}) {
    const seakeep::test::CliRun r = run(write(b.file, b.text) + " --omega-rad-s 1 --out " + out);
    EXPECT_EQ(r.code, 3) << b.file << ": " << r.err;
    EXPECT_NE(r.err.find(b.expect), std::string::npos) << b.file << ": " << r.err;
    EXPECT_NE(r.err.find(b.file), std::string::npos) << r.err;  // names the file
  }
  const std::string ok = kExamples + "rectangle_b2_t1.csv";
  EXPECT_EQ(run(ok + " --out " + out).code, 2);                                      // no frequencies
  EXPECT_EQ(run(ok + " --omega-rad-s 1 --nondim-range 0.1 1 3 --out " + out).code, 2);  // both
  EXPECT_EQ(run(ok + " --omega-rad-s 1 --method pdstrip --out " + out).code, 2);
  EXPECT_EQ(run(ok + " --omega-rad-s 1,-2 --out " + out).code, 3);
  EXPECT_EQ(run(ok + " --nondim-range 0.1 1 2.5 --out " + out).code, 3);
  EXPECT_EQ(run(ok + " --omega-rad-s 1 --segments 1 --out " + out).code, 3);
  EXPECT_EQ(run(ok + " --omega-rad-s 1 --rho -5 --out " + out).code, 3);
  // A section without a Lewis form (a very fine wedge: sigma = 0.5 with B/2T = 0.1).
  const seakeep::test::CliRun lewis = run(write("wedge.csv", "y_m,z_m\n0,-10\n2,0\n") + " --omega-rad-s 1 --method lewis --out " + out);
  EXPECT_EQ(lewis.code, 3) << lewis.err;
  EXPECT_NE(lewis.err.find("no Lewis form"), std::string::npos) << lewis.err;
}
