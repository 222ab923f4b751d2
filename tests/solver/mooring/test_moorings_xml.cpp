// The <moorings> reader: the seed case's line (EA = E pi d^2/4 = 4995 N, REFERENCE.md), the
// MoorDynPlus options, and errors that name the file, line and element.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include <pugixml.hpp>

#include "helpers.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"
#include "wavetank/solver/mooring/moorings_xml.hpp"

namespace {

namespace mr = wavetank::solver::mooring;
using mooring_test::mag;

const std::string kSeed = std::string(MOORING_TEST_DATA) + "/nanociem_moored_waveC.xml";

TEST(MooringXml, SeedCaseLineHasEAFromYoungsModulusTimesArea) {
  const mr::MooringCase mc = mr::read_mooring_case(kSeed);
  const mr::MooringConfig& c = mc.config;
  ASSERT_EQ(c.lines.size(), 1u);
  const mr::LineConfig& l = c.lines[0];
  // 1.59e9 N/m^2 * pi/4 * (2 mm)^2 = 4995.1 N.
  EXPECT_NEAR(l.props.ea, 1.59e9 * std::numbers::pi / 4.0 * 0.002 * 0.002, 1e-6);
  EXPECT_NEAR(l.props.ea, 4995.0, 0.5);
  EXPECT_NEAR(l.props.diameter, 0.002, 1e-15);
  EXPECT_NEAR(l.props.mass_per_length, 0.00077, 1e-15);
  EXPECT_NEAR(l.props.ba, -0.8, 1e-15);
  EXPECT_NEAR(l.props.cdn, 1.6, 1e-15);
  EXPECT_NEAR(l.props.cdt, 0.05, 1e-15);
  EXPECT_NEAR(l.props.length, 0.075, 1e-15);
  EXPECT_EQ(l.props.segments, 5);
  EXPECT_EQ(l.body_ref, 15u);
  EXPECT_NEAR(l.fairlead[2], -0.0368, 1e-15);
  EXPECT_NEAR(l.anchor[2], -0.1, 1e-15);
  EXPECT_NEAR(l.anchor[0], 0.925, 1e-15);
  ASSERT_EQ(c.bodies.size(), 1u);
  EXPECT_EQ(c.bodies[0].ref, 15u);
  EXPECT_NEAR(c.bodies[0].centre[0], 0.925, 1e-15);  // the mk 15 <drawsphere> point
  EXPECT_NEAR(c.bodies[0].centre[2], 0.0, 1e-15);
  EXPECT_NEAR(c.env.water_depth, 0.13, 1e-15);
  EXPECT_NEAR(c.env.dt_m, 1e-6, 1e-20);
  EXPECT_FALSE(c.env.dt_m_auto);
  EXPECT_NEAR(c.env.cd_scale_ic, 2.0, 1e-15);
  EXPECT_NEAR(c.env.tmax_ic, 1.0, 1e-15);
  EXPECT_NEAR(c.env.rho_w, 1000.0, 1e-12);
  EXPECT_NEAR(mc.time_max, 15.0, 1e-12);
  EXPECT_NEAR(mc.time_out, 0.02, 1e-15);
  // The seed's dtM = 1e-6 s is accepted: below the limit of the 4995 N line.
  const mr::MooringSystem sys(c);
  EXPECT_GT(sys.stability().limit, 1e-6);
  EXPECT_NEAR(sys.dt_m(), 1e-6, 1e-20);
}

TEST(MooringXml, SeedLineRelaxesToTheFloatingLineStatics) {
  // The seed's line is lighter than the water it displaces (0.77 g/m against rho_w A =
  // 3.14 g/m): at rest it floats up from the anchor, four segments taut and the top one slack
  // below the fairlead. Statics of the lumped line with buoyancy b per length: segment k
  // (k = 0..3) carries (4 - k) b l, so MoorDyn's anchor tension (segment 0) is 4 b l and its
  // fairlead tension (the slack segment 4) zero; the net force on the anchor node adds its own
  // b l / 2, the fairlead node feels only its b l / 2.
  const mr::MooringCase mc = mr::read_mooring_case(kSeed);
  mr::MooringSystem sys(mc.config);
  const mr::RelaxationReport rep = sys.relax();
  ASSERT_TRUE(rep.static_converged)
      << rep.static_lines[0].iterations << " iterations, residual " << rep.static_residual << " N";
  EXPECT_FALSE(rep.ran);  // the dynamic relaxation runs only where the static solve fails
  const double b = -sys.line(0).wet_weight_per_length();
  ASSERT_GT(b, 0.0);
  const double l = 0.015;
  const mr::EndTensions t = sys.tensions()[0];
  EXPECT_NEAR(t.anchor, 4.0 * b * l, 1e-6 * 4.0 * b * l);
  EXPECT_NEAR(t.fairlead, 0.0, 1e-9 * b * l);
  EXPECT_NEAR(mag(t.anchor_force), 4.5 * b * l, 1e-6 * 4.5 * b * l);
  EXPECT_NEAR(mag(t.fairlead_force), 0.5 * b * l, 1e-6 * 0.5 * b * l);
  EXPECT_NEAR(sys.line(0).positions()[4][2], -0.1 + 4 * l, 1e-6);
}

// A minimal <moorings> block with `line_extra` inside <line> and `options` in solverOptions.
std::string block(const std::string& line_extra, const std::string& options = "",
                  const std::string& segments = "10") {
  return "<moorings>\n<mooredfloatings><floating mkbound=\"7\"/></mooredfloatings>\n"
         "<moordyn>\n<solverOptions><waterDepth value=\"1\"/>" +
         options +
         "</solverOptions>\n<bodies><body ref=\"7\"/></bodies>\n<lines>\n"
         "<linedefault><ea value=\"100\"/><diameter value=\"0.01\"/>"
         "<massDenInAir value=\"0.2\"/></linedefault>\n"
         "<line><vesselconnection bodyref=\"7\" x=\"0\" y=\"0\" z=\"-0.1\"/>"
         "<fixconnection x=\"0.5\" y=\"0\" z=\"-0.9\"/><length value=\"1\"/>"
         "<segments value=\"" +
         segments + "\"/>" + line_extra + "</line>\n</lines>\n</moordyn>\n</moorings>\n";
}

mr::MooringConfig read(const std::string& text) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_string(text.c_str()));
  mr::MooringReadContext ctx;
  ctx.source = "test.xml";
  ctx.text = text;
  ctx.bodies.push_back(mr::MooringBody{7, {0.0, 0.0, 0.0}, -1.0});
  return mr::read_moorings(doc.child("moorings"), ctx);
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MooringXml, LineValuesOverrideTheDefaultsAndEaIsTakenAsIs) {
  const mr::MooringConfig c = read(block("<ea value=\"250\"/><ba value=\"3\"/>"));
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_NEAR(c.lines[0].props.ea, 250.0, 1e-12);
  EXPECT_NEAR(c.lines[0].props.ba, 3.0, 1e-12);
  EXPECT_NEAR(c.lines[0].props.mass_per_length, 0.2, 1e-15);
  EXPECT_TRUE(c.env.dt_m_auto);  // MoorDynPlus: dtM auto unless auto="false"
  // A line-level <e> replaces the default's EA by E A.
  const mr::MooringConfig e = read(block("<e value=\"1e6\"/>"));
  EXPECT_NEAR(e.lines[0].props.ea, 1e6 * std::numbers::pi / 4.0 * 1e-4, 1e-9);
}

TEST(MooringXml, ErrorsNameTheFileLineAndElement) {
  std::string msg = error_of(block("<e value=\"1e6\"/><ea value=\"3\"/>"));
  EXPECT_NE(msg.find("<e> and <ea>"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.xml:"), std::string::npos) << msg;
  msg = error_of(block("<colour value=\"red\"/>"));
  EXPECT_NE(msg.find("<colour>"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.xml:8:"), std::string::npos) << msg;  // the <line> is on line 8
  msg = error_of(block("", "<waveKin value=\"1\"/>"));
  EXPECT_NE(msg.find("waveKin"), std::string::npos) << msg;
  msg = error_of(block("<connect conref=\"1\"/>"));
  EXPECT_NE(msg.find("not implemented"), std::string::npos) << msg;
  msg = error_of(block("<segments value=\"12\"/>"));
  EXPECT_NE(msg.find("more than once"), std::string::npos) << msg;
  const std::string frac = block("", "", "2.5");
  msg = error_of(frac);
  EXPECT_NE(msg.find("whole number"), std::string::npos) << msg;
  msg = error_of(block("", "<dtM value=\"#1e-4\"/>"));
  EXPECT_NE(msg.find("expressions"), std::string::npos) << msg;
}

TEST(MooringXml, UnknownBodyCentreIsAnError) {
  const std::string text = block("");
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(text.c_str()));
  mr::MooringReadContext ctx;
  ctx.source = "test.xml";
  try {
    (void)mr::read_moorings(doc.child("moorings"), ctx);
    ADD_FAILURE() << "no error for a body of unknown centre";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("body 7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("MooringReadContext::bodies"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("--"), std::string::npos) << msg;  // no command-line flag
  }
}

// read_mooring_case's messages and notes name its argument, not `wavetank mooring`'s flag.
TEST(MooringXml, CaseWithoutTheBodyCentreNamesTheCentreArgument) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "mooring_no_centre.xml";
  {
    std::ofstream out(file);
    out << "<case><casedef/><execution><special>\n"
        << block("") << "</special></execution></case>\n";
  }
  try {
    (void)mr::read_mooring_case(file.string());
    ADD_FAILURE() << "no error for a body whose centre the case does not give";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("moored body 7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("read_mooring_case(centre)"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("--"), std::string::npos) << msg;
  }
  const mr::MooringCase mc =
      mr::read_mooring_case(file.string(), wavetank::solver::Vec3{0.5, 0, 0});
  ASSERT_EQ(mc.notes.size(), 1u);
  EXPECT_NE(mc.notes[0].find("read_mooring_case(centre)"), std::string::npos) << mc.notes[0];
  EXPECT_NE(mc.notes[0].find("0.5"), std::string::npos) << mc.notes[0];
  std::filesystem::remove(file);
}

}  // namespace
