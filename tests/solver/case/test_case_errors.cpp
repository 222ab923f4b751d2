// Every malformed or unsupported input is an error naming the file, line, element and (where
// there is one) the attribute or parameter key.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "case_text.hpp"

namespace wavetank::solver::test {
namespace {

/// Reads `text` expecting an error whose message contains every string of `parts`.
void expect_error(const std::string& text, const std::vector<std::string>& parts) {
  try {
    read_case_text(text, "bad.xml");
    FAIL() << "no error; expected one naming " << parts.front();
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg;
  }
}

/// The 1-based line of the first occurrence of `needle` in `text`, as "bad.xml:N:".
std::string line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n' ? 1 : 0;
  return "bad.xml:" + std::to_string(line) + ":";
}

CaseText base() {
  CaseText t;
  t.commands = R"(<setmkfluid mk="0" /><drawbox><boxfill>solid</boxfill>
      <point x="0" y="0" z="0" /><size x="0.5" y="0" z="0.5" /></drawbox>)";
  return t;
}

TEST(CaseErrors, MalformedXmlNamesTheLine) {
  const std::string text = "<case>\n<casedef>\n<constantsdef>\n</casedef>\n</case>\n";
  expect_error(text, {"bad.xml:4:", "malformed XML"});
}

TEST(CaseErrors, UnsupportedGenCaseCommand) {
  CaseText t = base();
  t.commands += "\n<drawwave depth=\"4\" />";
  const std::string s = t.str();
  expect_error(s, {line_of(s, "<drawwave"), "<drawwave>", "not supported"});
}

// <redraw*> with what GenCase would not read: each error names the line, the attribute and
// what is expected.
TEST(CaseErrors, RedrawNearAndRedrawBoxNameTheirBadAttributes) {
  const struct {
    const char* command;
    const char* says;
  } bad[] = {
      {R"(<redrawnear targettp="wall" bordertp="bound" />)", "expected void, bound or fluid"},
      {R"(<redrawnear targettp="void" />)", "attribute 'bordertp'"},
      {R"(<redrawnear times="0" targettp="void" bordertp="bound" />)", "expected 1 to 1000"},
      {R"(<redrawnear targettp="void" targetmk="2" bordertp="bound" />)", "a void node has no mk"},
      {R"(<redrawnear targettp="void" bordertp="fluid" bordermk="-1" />)", "must be >= 0"},
      {R"(<redrawbox mkfluid="0" mkbound="1"><point x="0" y="0" z="0" /></redrawbox>)",
       "one of mkfluid or mkbound"},
  };
  for (const auto& b : bad) {
    CaseText t = base();
    t.commands += std::string("\n<setmkbound mk=\"1\" />\n") + b.command;
    const std::string s = t.str();
    const std::string first = std::string(b.command).substr(0, 12);
    expect_error(s, {line_of(s, first), b.says});
  }
}

TEST(CaseErrors, BadExpressionNamesTheAttribute) {
  CaseText t = base();
  t.commands +=
      "\n<setmkbound mk=\"1\" /><drawbox><boxfill>solid</boxfill>\n"
      "<point x=\"0\" y=\"0\" z=\"#1+*Dp\" /><size x=\"1\" y=\"0\" z=\"1\" /></drawbox>";
  const std::string s = t.str();
  expect_error(s, {line_of(s, "#1+*Dp"), "<point> attribute 'z'", "#1+*Dp", "unexpected '*'"});
}

TEST(CaseErrors, NotANumber) {
  CaseText t = base();
  t.parameters += "\n<parameter key=\"Visco\" value=\"abc\" />";
  const std::string s = t.str();
  expect_error(s, {line_of(s, "value=\"abc\""), "<parameter> attribute 'value'", "abc"});
}

// ShiftTFS is in [0, 3) by the table; in 2D it must also be below 2, the divergence of
// position in a full support, which the reader checks once it knows the case is 2D.
TEST(CaseErrors, ShiftTfsNotBelowTheDimensionIn2D) {
  CaseText t = base();
  t.parameters +=
      "\n<parameter key=\"Shifting\" value=\"2\" />"
      "<parameter key=\"ShiftTFS\" value=\"2.75\" />";
  const std::string s = t.str();
  expect_error(s, {line_of(s, "value=\"2.75\""), "ShiftTFS: 2.75 must be below 2 in 2D"});
}

TEST(CaseErrors, UnsupportedParameters) {
  struct P {
    const char* xml;
    const char* says;
  } cases[] = {
      {R"(<parameter key="Shifting" value="4" />)", "Shifting: advanced shifting"},
      {R"(<parameter key="Shifting" value="5" />)", "Shifting: expected 0"},
      {R"(<parameter key="ShiftCoef" value="0.5" />)", "ShiftCoef: must be <= 0"},
      {R"(<parameter key="ShiftTFS" value="-1" />)", "ShiftTFS: must be in [0, 3)"},
      {R"(<parameter key="ShiftTFS" value="3" />)", "ShiftTFS: must be in [0, 3)"},
      {R"(<parameter key="ViscoTreatment" value="3" />)", "ViscoTreatment: expected 1"},
      {R"(<parameter key="RigidAlgorithm" value="3" />)", "RigidAlgorithm: Chrono"},
      {R"(<parameter key="StepAlgorithm" value="3" />)", "StepAlgorithm: expected 1"},
      {R"(<parameter key="VerletSteps" value="0" />)", "VerletSteps: must be >= 1"},
      {R"(<parameter key="VerletSteps" value="2.5" />)", "VerletSteps: must be a whole number"},
      {R"(<parameter key="VerletSteps" value="-40" />)", "VerletSteps: must be >= 1"},
      {R"(<parameter key="DtAllParticles" value="2" />)", "DtAllParticles: expected 0"},
      {R"(<parameter key="MinFluidStop" value="1.5" />)", "MinFluidStop: must be in [0, 1]"},
      {R"(<parameter key="MinFluidStop" value="-0.1" />)", "MinFluidStop: must be in [0, 1]"},
      {R"(<parameter key="Kernel" value="3" />)", "Kernel: expected 1"},
      {R"(<parameter key="Boundary" value="3" />)", "Boundary: expected 1 (DBC)"},
      {R"(<parameter key="DtFixedFile" value="dt.dat" />)", "DtFixedFile"},
      {R"(<parameter key="NoSuchKey" value="1" />)", "parameter \"NoSuchKey\" is not supported"},
  };
  for (const P& p : cases) {
    CaseText t = base();
    t.parameters += std::string("\n") + p.xml;
    const std::string s = t.str();
    expect_error(s, {line_of(s, p.xml), "<parameter>", p.says});
  }
}

// SlipMode and NoPenetration: out-of-range codes, and either asked for where it would do
// nothing (SlipMode 2/3 without mDBC, NoPenetration with SlipMode 1), are errors naming the
// offending parameter's line (each parameter is on a line of its own, so the line tells which).
TEST(CaseErrors, SlipModeAndNoPenetration) {
  struct P {
    const char* params;  // each on its own line after the defaults
    const char* needle;  // the parameter the error must name
    const char* says;
  } cases[] = {
      {"<parameter key=\"Boundary\" value=\"2\" />\n<parameter key=\"SlipMode\" value=\"4\" />",
       "key=\"SlipMode\"", "SlipMode: expected 1 (wall velocity), 2 (no-slip) or 3 (free-slip)"},
      {"<parameter key=\"Boundary\" value=\"2\" />\n<parameter key=\"SlipMode\" value=\"0\" />",
       "key=\"SlipMode\"", "SlipMode: expected 1"},
      {"<parameter key=\"Boundary\" value=\"1\" />\n<parameter key=\"SlipMode\" value=\"2\" />",
       "key=\"SlipMode\"", "SlipMode: 2 and 3 apply to mDBC only (Boundary 2)"},
      {"<parameter key=\"SlipMode\" value=\"3\" />\n<parameter key=\"Boundary\" value=\"1\" />",
       "key=\"SlipMode\"", "SlipMode: 2 and 3 apply to mDBC only"},
      {"<parameter key=\"SlipMode\" value=\"3\" />", "key=\"SlipMode\"",
       "SlipMode: 2 and 3 apply to mDBC only"},  // DBC by default
      {"<parameter key=\"Boundary\" value=\"2\" />\n<parameter key=\"SlipMode\" value=\"1\" "
       "/>\n<parameter key=\"NoPenetration\" value=\"1\" />",
       "key=\"NoPenetration\"", "NoPenetration: applies with SlipMode 2 (no-slip) or 3"},
      {"<parameter key=\"Boundary\" value=\"2\" />\n<parameter key=\"NoPenetration\" "
       "value=\"true\" />",
       "key=\"NoPenetration\"", "NoPenetration: applies with SlipMode 2"},  // SlipMode 1 default
      {"<parameter key=\"Boundary\" value=\"2\" />\n<parameter key=\"SlipMode\" value=\"3\" "
       "/>\n<parameter key=\"NoPenetration\" />",
       "key=\"NoPenetration\"", "NoPenetration: expected a value"},
      {"<parameter key=\"Boundary\" value=\"2\" />\n<parameter key=\"SlipMode\" value=\"3\" "
       "/>\n<parameter key=\"NoPenetration\" value=\"yes\" />",
       "key=\"NoPenetration\"", "expected true/false/1/0"},
      {"<parameter key=\"Boundary\" value=\"2\" />\n<parameter key=\"SlipMode\" value=\"3\" "
       "/>\n<parameter key=\"StepAlgorithm\" value=\"1\" />\n<parameter key=\"NoPenetration\" "
       "value=\"1\" />",
       "key=\"NoPenetration\"", "NoPenetration: with StepAlgorithm 1 (Verlet) it is not"},
  };
  for (const P& p : cases) {
    CaseText t = base();
    t.parameters += std::string("\n") + p.params;
    const std::string s = t.str();
    ASSERT_NE(s.find(p.needle), std::string::npos);
    expect_error(s, {line_of(s, p.needle), "<parameter>", p.says});
  }
}

TEST(CaseErrors, FloatingErrorsNameTheElement) {
  // A floating needs particles, a mass, and only what is implemented.
  struct Bad {
    const char* floating;
    const char* needle;
    const char* says;
  };
  const Bad bad[] = {
      {"<floating mkbound=\"3\"><massbody value=\"1\" /></floating>", "<floating mkbound=\"3\"",
       "no particles were drawn with mkbound 3"},
      {"<floating mkbound=\"1\" />", "<floating mkbound=\"1\"",
       "needs <massbody>, rhopbody or relativeweight"},
      {"<floating mkbound=\"1\" rhopbody=\"500\"><massbody value=\"1\" /></floating>",
       "<floating mkbound", "one of massbody, rhopbody or relativeweight"},
      {"<floating mkbound=\"1\" relativeweight=\"0.5\"><massbody value=\"1\" /></floating>",
       "<floating mkbound", "one of massbody, rhopbody or relativeweight"},
      {"<floating mkbound=\"1\" relativeweight=\"0.5\" rhopbody=\"500\" />", "<floating mkbound",
       "one of massbody, rhopbody or relativeweight"},
      {"<floating mkbound=\"1\" relativeweight=\"0\" />", "<floating mkbound",
       "relativeweight must be > 0"},
      {"<floating mkbound=\"1\" relativeweight=\"heavy\" />", "<floating mkbound",
       "relativeweight"},
      {"<floating mkbound=\"1\"><massbody value=\"1\" /><linearforce /></floating>", "<linearforce",
       "external forces"},
      {"<floating mkbound=\"1\"><massbody value=\"1\" /><colour /></floating>", "<colour",
       "not supported in <floating>"},
      {"<floating mkbound=\"1\"><massbody value=\"-2\" /></floating>", "<floating mkbound",
       "massbody must be > 0"},
      {"<floating mkbound=\"1\"><massbody value=\"1\" /><rotationDOF x=\"2\" /></floating>",
       "<rotationDOF", "expected 0 (locked) or 1 (free)"},
  };
  for (const Bad& b : bad) {
    CaseText t = base();
    t.commands += R"(<setmkbound mk="1" /><drawbox><boxfill>solid</boxfill>
      <point x="1" y="0" z="0" /><size x="0.2" y="0" z="0.2" /></drawbox>)";
    t.casedef_extra = std::string("<floatings>\n") + b.floating + "</floatings>";
    const std::string s = t.str();
    expect_error(s, {line_of(s, b.needle), b.says});
  }
  // A floating that also has a <motion>.
  CaseText m = base();
  m.commands += R"(<setmkbound mk="1" /><drawbox><boxfill>solid</boxfill>
      <point x="1" y="0" z="0" /><size x="0.2" y="0" z="0.2" /></drawbox>)";
  m.casedef_extra =
      "<floatings><floating mkbound=\"1\"><massbody value=\"1\" /></floating></floatings>"
      "<motion><objreal ref=\"1\"><begin mov=\"1\" start=\"0\" /><mvnull id=\"1\" />"
      "</objreal></motion>";
  expect_error(m.str(), {"mkbound 1 is both a floating and a moving boundary"});
  // Moorings attached to a body that is not a floating.
  CaseText u = base();
  u.special =
      "\n<moorings><mooredfloatings><floating mkbound=\"7\" /></mooredfloatings></moorings>";
  const std::string s = u.str();
  expect_error(s, {line_of(s, "<moorings>")});
}

TEST(CaseErrors, UnsupportedSpecialElements) {
  for (const char* e : {"<inout />", "<chrono />", "<relaxationzones />"}) {
    CaseText t = base();
    t.special = std::string("\n") + e;
    const std::string s = t.str();
    const std::string name = std::string(e).substr(0, std::string(e).size() - 3) + ">";
    expect_error(s, {line_of(s, e), name, "not supported"});
  }
  CaseText f = base();
  f.special = "\n<wavepaddles><piston_awas><mkbound value=\"0\" /></piston_awas></wavepaddles>";
  std::string s = f.str();
  expect_error(s, {line_of(s, "<piston_awas>"), "<piston_awas>", "wave paddle type not supported"});
  CaseText g = base();
  g.special = "\n<gauges><flow name=\"f\" /></gauges>";
  s = g.str();
  expect_error(s, {line_of(s, "<flow"), "<flow>", "gauge type not supported"});
  CaseText d = base();
  d.special = "\n<damping><dampingbox /></damping>";
  s = d.str();
  expect_error(s, {line_of(s, "<dampingbox"), "<dampingbox>", "not supported"});
  CaseText i = base();
  i.special = "\n<initialize><fluidvelocity mkfluid=\"0\" /></initialize>";
  s = i.str();
  expect_error(s, {line_of(s, "<fluidvelocity"), "<fluidvelocity>", "not supported"});
}

TEST(CaseErrors, PistonWithoutMotionAndUnsupportedMotions) {
  CaseText t = base();
  t.special =
      "\n<wavepaddles><piston><mkbound value=\"10\" /><depth value=\"1\" />"
      "<waveheight value=\"0.1\" /><waveperiod value=\"1\" /></piston></wavepaddles>";
  std::string s = t.str();
  expect_error(s, {"<mkbound> attribute 'value'", "mkbound 10 has no <objreal>"});
  CaseText m = base();
  m.casedef_extra =
      "<motion><objreal ref=\"0\"><begin mov=\"1\" start=\"0\" />\n"
      "<mvspiral id=\"1\" duration=\"1\"><center x=\"0\" y=\"0\" z=\"0\" /></mvspiral>"
      "</objreal></motion>";
  s = m.str();
  expect_error(s, {line_of(s, "<mvspiral "), "<mvspiral>", "motion type not supported"});
  CaseText n = base();
  n.casedef_extra =
      "<motion><objreal ref=\"0\"><begin mov=\"1\" start=\"0\" />\n"
      "<wait id=\"1\" duration=\"1\" next=\"2\" /></objreal></motion>";
  s = n.str();
  expect_error(s, {line_of(s, "<wait"), "<wait> attribute 'next'", "no movement with id 2"});
}

TEST(CaseErrors, GeometryErrors) {
  CaseText a;
  a.commands =
      "<drawbox><boxfill>solid</boxfill><point x=\"0\" y=\"0\" z=\"0\" />"
      "<size x=\"1\" y=\"0\" z=\"1\" /></drawbox>";
  expect_error(a.str(), {"<drawbox>", "no <setmkbound>"});
  CaseText b = base();
  b.commands +=
      "\n<fillbox x=\"0\" y=\"0\" z=\"0\"><modefill>bound</modefill>"
      "<point x=\"0\" y=\"0\" z=\"0\" /><size x=\"1\" y=\"0\" z=\"1\" /></fillbox>";
  std::string s = b.str();
  expect_error(s, {line_of(s, "<modefill>bound"), "<modefill>", "only void"});
  CaseText c = base();
  c.commands += "\n<runlist name=\"nope\" />";
  s = c.str();
  expect_error(s,
               {line_of(s, "<runlist"), "<runlist> attribute 'name'", "no <list name=\"nope\">"});
  CaseText d = base();
  d.commands +=
      "\n<setmkbound mk=\"0\" /><drawbox><boxfill>bottom</boxfill>\n"
      "<point x=\"0\" y=\"0\" z=\"0\" /><size x=\"1\" y=\"0\" z=\"1\" /><layers vdp=\"0,1*\" />"
      "</drawbox>";
  s = d.str();
  expect_error(s, {line_of(s, "<layers"), "<layers> attribute 'vdp'", "'*'"});
  CaseText e = base();
  e.commands +=
      "\n<setmkbound mk=\"0\" /><drawbox><boxfill>middle</boxfill>"
      "<point x=\"0\" y=\"0\" z=\"0\" /><size x=\"1\" y=\"0\" z=\"1\" /></drawbox>";
  s = e.str();
  expect_error(s, {line_of(s, "<boxfill>middle"), "<boxfill>", "unknown boxfill \"middle\""});
  CaseText f = base();
  f.definition =
      R"(<definition><pointmin x="0" y="0" z="0" /><pointmax x="1" y="0" z="1" /></definition>)";
  expect_error(f.str(), {"<definition>", "missing attribute 'dp'"});
  CaseText g = base();
  g.commands += "\n<scale x=\"2\" y=\"1\" z=\"1\" />";
  s = g.str();
  expect_error(s, {line_of(s, "<scale"), "<scale>", "not supported"});
  CaseText h = base();
  h.commands +=
      "\n<setmkbound mk=\"300\" /><drawbox><boxfill>solid</boxfill>"
      "<point x=\"0\" y=\"0\" z=\"0\" /><size x=\"1\" y=\"0\" z=\"1\" /></drawbox>";
  expect_error(h.str(), {"<geometry>", "mkbound 300 is not below mkconfig's boundcount"});
}

TEST(CaseErrors, ConstantsErrors) {
  CaseText t = base();
  t.constants = R"(<gravity x="0" y="0" z="-9.81" /><hswl value="0" auto="true" />
      <gamma value="7" /><coefsound value="20" /><coefh value="1" /><cflnumber value="0.2" />)";
  expect_error(t.str(), {"<constantsdef>", "missing <rhop0> (or <rho0>)"});
  CaseText u = base();
  u.constants += "\n<lattice bound=\"3\" fluid=\"1\" />";
  const std::string s = u.str();
  expect_error(s, {line_of(s, "<lattice"), "<lattice>", "expected 1 (cubic) or 2 (body-centred)"});
  CaseText v = base();
  v.commands = "";  // no fluid: hswl auto has nothing to measure
  expect_error(v.auto_hswl().str(), {"<hswl>", "auto needs fluid particles"});
}

TEST(CaseErrors, MissingFile) {
  try {
    read_case("/nonexistent/case.xml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/case.xml"), std::string::npos);
  }
}

}  // namespace
}  // namespace wavetank::solver::test

namespace wavetank::solver::test {
namespace {

// A definition box of more nodes along one axis than any geometry can hold (a fuzzed case:
// pointmax x = 5.2e61 m) is refused naming <pointmax>, not converted into an overflowing node
// count; a shape drawn absurdly far outside the box is clipped away like any shape outside it.
TEST(CaseErrors, DefinitionBoxOfTooManyNodes) {
  CaseText t = base();
  t.definition = R"(<definition dp="0.1"><pointmin x="-1" y="0" z="-1" />
        <pointmax x="5.2e61" y="0" z="3" /></definition>)";
  const std::string s = t.str();
  expect_error(s, {line_of(s, "<pointmax"), "<pointmax>", "along x", "at most 4e9"});
}

TEST(CaseElements, AShapeFarOutsideTheBoxIsClippedAway) {
  CaseText t = base();
  t.commands += R"(<setmkbound mk="1" /><drawbox><boxfill>solid</boxfill>
      <point x="1e70" y="0" z="-1e70" /><size x="1e70" y="0" z="1" /></drawbox>)";
  const Case c = read_case_text(t.str(), "far.xml");
  for (const Vec3& p : c.particles.position) {
    EXPECT_LT(std::abs(p[0]), 10.0);
    EXPECT_LT(std::abs(p[2]), 10.0);
  }
  std::size_t bound = 0;
  for (ParticleKind k : c.particles.kind) bound += k != ParticleKind::fluid ? 1 : 0;
  EXPECT_EQ(bound, 0u);  // nothing of the far box inside the definition
}

// <floating relativeweight="W">: GenCase's third way to give a body's mass (JSpaceFloating:
// one of massbody, relativeweight, rhopbody), its density W times the fluid's rho0. The box
// 0.2 x 0.2 m at dp 0.1 m, drawn full, is 3 x 3 nodes: 9 particles of 0.01 m^2, so W = 0.5
// with rho0 = 1000 kg/m^3 weighs 0.5 * 1000 * 9 * 0.01 = 45 kg/m, as rhopbody 500 does.
TEST(CaseElements, FloatingRelativeWeightIsItsDensityOverRho0) {
  for (const char* attr : {"relativeweight=\"0.5\"", "rhopbody=\"500\""}) {
    SCOPED_TRACE(attr);
    CaseText t = base();
    t.commands += R"(<setmkbound mk="1" /><drawbox><boxfill>solid</boxfill>
      <point x="1" y="0" z="0" /><size x="0.2" y="0" z="0.2" /></drawbox>)";
    t.casedef_extra = std::string("<floatings><floating mkbound=\"1\" ") + attr + " /></floatings>";
    const Case c = t.read();
    ASSERT_EQ(c.floatings.size(), 1u);
    EXPECT_EQ(c.floatings[0].count, 9u);
    EXPECT_NEAR(c.floatings[0].mass, 45.0, 1e-9);
  }
}

// A floating's material (property="NAME") and <properties> (the materials' file and links)
// serve DEM and Chrono contact only, which are refused (RigidAlgorithm 2, 3): with RigidAlgorithm
// 0 or 1 DualSPHysics does not use them, so they are read with a warning each and the body is
// the same as without them (DualSPHysics's others/Restart/CaseOpenFtMove writes both).
TEST(CaseElements, FloatingMaterialsAreReadWithAWarningAndNotUsed) {
  auto text = [](bool materials) {
    CaseText t = base();
    t.commands += R"(<setmkbound mk="1" /><drawbox><boxfill>solid</boxfill>
      <point x="1" y="0" z="0" /><size x="0.2" y="0" z="0.2" /></drawbox>)";
    t.casedef_extra = materials
                          ? R"(<floatings><floating mkbound="1" rhopbody="500" property="pvc" />
      </floatings><properties><propertyfile file="Floating_Materials.xml" path="materials" />
      <links><link mkbound="0" property="steel" /></links></properties>)"
                          : R"(<floatings><floating mkbound="1" rhopbody="500" /></floatings>)";
    return t;
  };
  const Case a = text(false).read(), b = text(true).read();
  ASSERT_EQ(b.floatings.size(), 1u);
  EXPECT_EQ(b.floatings[0].count, a.floatings[0].count);
  EXPECT_NEAR(b.floatings[0].mass, a.floatings[0].mass, 1e-12 * a.floatings[0].mass);
  EXPECT_EQ(b.particles.size(), a.particles.size());
  int said = 0;
  for (const std::string& w : b.warnings)
    if (w.find("not used") != std::string::npos &&
        (w.find("property=\"pvc\"") != std::string::npos ||
         w.find("<properties>") != std::string::npos))
      ++said;
  EXPECT_EQ(said, 2);
  // With DEM the case is refused all the same, naming RigidAlgorithm.
  CaseText dem = text(true);
  dem.parameters += R"(<parameter key="RigidAlgorithm" value="2" />)";
  expect_error(dem.str(), {"RigidAlgorithm", "DEM"});
}

// <special><timeout> (DualSPHysics's JDsOutputTime): its <tout> entries in order; an entry
// that does not go forward in time, a timeout <= 0, a negative time, another element or no
// entry at all is an error naming the element; active="false" leaves the plain TimeOut.
TEST(CaseElements, TimeOutTableIsReadAndCheckedAsDualSPHysics) {
  CaseText t = base();
  t.commands += R"(<setmkfluid mk="0" /><drawbox><boxfill>solid</boxfill>
      <point x="0" y="0" z="0" /><size x="1" y="0" z="0.4" /></drawbox>)";
  CaseText ok = t;
  ok.special = R"(<timeout><tout time="0.05" timeout="0.01" /><tout time="0.1" timeout="0.07" />
      </timeout>)";
  const Case c = ok.read();
  ASSERT_EQ(c.parameters.time_out_table.size(), 2u);
  EXPECT_NEAR(c.parameters.time_out_table[1].time, 0.1, 1e-15);
  EXPECT_NEAR(c.parameters.time_out_table[1].interval, 0.07, 1e-15);
  CaseText off = t;
  off.special = R"(<timeout active="false"><tout time="0" timeout="0.5" /></timeout>)";
  EXPECT_TRUE(off.read().parameters.time_out_table.empty());
  const struct {
    const char* special;
    const char* needle;
    const char* says;
  } bad[] = {
      {R"(<timeout><tout time="0.2" timeout="0.01" /><tout time="0.1" timeout="0.01" /></timeout>)",
       "<tout time=\"0.1\"", "must be after the previous"},
      {R"(<timeout><tout time="0" timeout="0" /></timeout>)", "<tout", "timeout"},
      {R"(<timeout><tout time="-1" timeout="0.1" /></timeout>)", "<tout", "must be >= 0"},
      {R"(<timeout><out time="0" timeout="0.1" /></timeout>)", "<out", "expected <tout"},
      {R"(<timeout></timeout>)", "<timeout", "needs at least one"},
  };
  for (const auto& b : bad) {
    CaseText e = t;
    e.special = b.special;
    const std::string s = e.str();
    expect_error(s, {line_of(s, b.needle), b.says});
  }
}

// IncZ, the older growth of the domain's top (DualSPHysics v5.0's JSph::LoadConfigParameters,
// deprecated there): the top rises by IncZ times the particles' height, as <simulationdomain>
// posmax z="default + (100 IncZ)%" does; beside a <simulationdomain> that is not all default
// it is an error, as in DualSPHysics.
TEST(CaseElements, IncZRaisesTheDomainsTopAsSimulationDomainDoes) {
  CaseText t = base();
  t.commands += R"(<setmkfluid mk="0" /><drawbox><boxfill>solid</boxfill>
      <point x="0" y="0" z="0" /><size x="1" y="0" z="0.4" /></drawbox>)";
  CaseText inc = t, dom = t;
  inc.parameters += R"(<parameter key="IncZ" value="0.5" />)";
  dom.parameters += R"(<simulationdomain><posmin x="default" y="default" z="default" />
      <posmax x="default" y="default" z="default + 50%" /></simulationdomain>)";
  const Case a = inc.read(), b = dom.read(), plain = t.read();
  const double height = plain.parameters.domain_max[2] - plain.parameters.domain_min[2];
  ASSERT_GT(height, 0.3);
  EXPECT_NEAR(a.parameters.domain_max[2], plain.parameters.domain_max[2] + 0.5 * height, 1e-12);
  EXPECT_NEAR(a.parameters.domain_max[2], b.parameters.domain_max[2], 1e-12);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(a.parameters.domain_min[k], b.parameters.domain_min[k], 1e-12);
  CaseText both = dom;
  both.parameters += R"(<parameter key="IncZ" value="0.5" />)";
  expect_error(both.str(), {"IncZ", "<simulationdomain>"});
}

// <exportvar> (GenCase passes variables on to DualSPHysics's execution section; here every
// variable is usable there already) and <cellsout> (GenCase's file of occupied cells) leave
// the particles as they are; the second says, once, that its file is not written. Malformed
// ones are refused naming the attribute.
TEST(CaseElements, ExportVarAndCellsOutLeaveTheParticlesAsTheyAre) {
  CaseText plain = base();
  plain.commands += R"(<newvar Depth="0.5" /><setmkfluid mk="0" /><drawbox><boxfill>solid</boxfill>
      <point x="0" y="0" z="0" /><size x="1" y="0" z="#Depth" /></drawbox>)";
  CaseText with = plain;
  with.commands +=
      R"(<exportvar vars="-all,Dp,Depth,PosMax*" /><exportvar vars="all,-Dp,-PosMin_?" />
      <cellsout file="cellsAll" /><cellsout file="cellsFluid0" mkfluid="0" />)";
  const Case a = plain.read(), b = with.read();
  ASSERT_GT(a.particles.size(), 0u);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_DOUBLE_EQ(a.particles.position[i][k], b.particles.position[i][k]);
  int said = 0;
  for (const std::string& w : b.warnings) said += w.find("<cellsout>") != std::string::npos ? 1 : 0;
  EXPECT_EQ(said, 1);

  const std::pair<const char*, const char*> bad[] = {
      {R"(<exportvar vars="" />)", "expected a list of variable names"},
      {R"(<exportvar />)", "vars"},
      {R"(<exportvar vars="Dp,Dep th" />)", "expected a variable name or pattern"},
      {R"(<exportvar vars="Dp,,Depth" />)", "expected a variable name or pattern"},
      {R"(<exportvar vars="-" />)", "expected a variable name or pattern"},
      {R"(<cellsout />)", "file"},
      {R"(<cellsout file="c" mkbound="one" />)", "mkbound"},
  };
  for (const auto& [xml, says] : bad) {
    SCOPED_TRACE(xml);
    CaseText t = base();
    t.commands += std::string("\n") + xml;
    const std::string txt = t.str();
    expect_error(txt, {line_of(txt, xml), says});
  }
}

}  // namespace
}  // namespace wavetank::solver::test
