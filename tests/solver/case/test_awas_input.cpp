// <awas_zsurf> (solver/case/case_awas.cpp): DualSPHysics's documented example
// (doc/xml_format/_FmtXML_WavePaddlesAwas.xml) reads into Motion::awas with its values and
// units, active="false" leaves the paddle without absorption, and every malformed or
// unsupported use is refused naming the element or attribute.
#include <gtest/gtest.h>

#include <string>

#include "case_text.hpp"

namespace wavetank::solver::test {
namespace {

CaseText tank(const std::string& paddle) {
  CaseText t = paddle_tank();
  t.special = "<wavepaddles>" + paddle + "</wavepaddles>";
  return t;
}

std::string piston(const std::string& awas, const std::string& extra = "") {
  return R"(<piston><mkbound value="10" /><depth value="0.5" /><waveheight value="0.05" />
      <waveperiod value="1.2" /><ramp value="2" />)" +
         extra + awas + "</piston>";
}

// The values of DualSPHysics's example, with gaugex by value.
const char* kExample = R"(<awas_zsurf>
    <startawas value="3" /><swl value="0.266" /><elevation value="2" />
    <gaugex value="0.05" /><gaugey value="1" /><gaugezmin value="0.05" />
    <gaugezmax value="0.5" /><gaugedp value="0.25" /><savedata value="1" />
    <limitace value="2" /><correction coefstroke="1.8" coefperiod="1" powerfunc="3" />
  </awas_zsurf>)";

TEST(AwasInput, DualSphysicsExampleReads) {
  const Case c = tank(piston(kExample)).read();
  ASSERT_EQ(c.motions.size(), 1u);
  ASSERT_TRUE(c.motions[0].awas.has_value());
  const AwasConfig& a = *c.motions[0].awas;
  EXPECT_DOUBLE_EQ(*a.start, 3.0);
  EXPECT_DOUBLE_EQ(a.swl, 0.266);
  EXPECT_EQ(a.elevation_order, 2);
  EXPECT_DOUBLE_EQ(*a.gauge_x, 0.05);
  EXPECT_EQ(a.gauge_x_unit, AwasConfig::Unit::metres);
  EXPECT_DOUBLE_EQ(a.gauge_y, 1.0);
  EXPECT_DOUBLE_EQ(*a.gauge_zmin, 0.05);
  EXPECT_DOUBLE_EQ(*a.gauge_zmax, 0.5);
  EXPECT_DOUBLE_EQ(a.gauge_dp, 0.25);
  EXPECT_DOUBLE_EQ(a.limit_ace, 2.0);
  EXPECT_DOUBLE_EQ(a.drift_stroke, 1.8);
  EXPECT_DOUBLE_EQ(a.drift_period, 1.0);
  EXPECT_DOUBLE_EQ(a.drift_power, 3.0);
  EXPECT_DOUBLE_EQ(a.law_period, 1.2);
  EXPECT_DOUBLE_EQ(a.law_ramp, 2.4);  // two periods
  EXPECT_FALSE(a.control_period.has_value());
  EXPECT_NE(a.where.find("test.xml:"), std::string::npos);
}

TEST(AwasInput, GaugeXInUnitsOfHOrDpAndTheDefaults) {
  const Case h =
      tank(piston(R"(<awas_zsurf><swl value="0.5" /><gaugex valueh="3" /></awas_zsurf>)")).read();
  EXPECT_EQ(h.motions[0].awas->gauge_x_unit, AwasConfig::Unit::h);
  EXPECT_DOUBLE_EQ(*h.motions[0].awas->gauge_x, 3.0);
  const Case d = tank(piston(R"(<awas_zsurf><swl value="0.5" /><gaugex valuedp="5" />
          <controlperiod value="0.01" /></awas_zsurf>)"))
                     .read();
  EXPECT_EQ(d.motions[0].awas->gauge_x_unit, AwasConfig::Unit::dp);
  EXPECT_DOUBLE_EQ(*d.motions[0].awas->control_period, 0.01);
  const Case z = tank(piston(R"(<awas_zsurf><swl value="0.5" /></awas_zsurf>)")).read();
  const AwasConfig& a = *z.motions[0].awas;
  EXPECT_FALSE(a.start || a.gauge_x || a.gauge_zmin || a.gauge_zmax || a.mass_coef);
  EXPECT_EQ(a.elevation_order, 2);  // DualSPHysics's defaults
  EXPECT_DOUBLE_EQ(a.gauge_dp, 0.1);
  EXPECT_DOUBLE_EQ(a.limit_ace, 2.0);
  EXPECT_DOUBLE_EQ(a.drift_stroke, 0.0);
}

TEST(AwasInput, InactiveAbsorptionIsLeftOut) {
  const Case c =
      tank(piston(R"(<awas_zsurf active="false"><swl value="0.5" /></awas_zsurf>)")).read();
  EXPECT_FALSE(c.motions[0].awas.has_value());
}

TEST(AwasInput, SpectrumPistonTakesIt) {
  const Case c = tank(R"(<piston_spectrum><mkbound value="10" /><depth value="0.5" />
      <spectrum value="jonswap" /><waveheight value="0.05" /><waveperiod value="1.5" />
      <ramptime value="3" /><awas_zsurf><swl value="0.5" /></awas_zsurf></piston_spectrum>)")
                     .read();
  ASSERT_TRUE(c.motions[0].awas.has_value());
  EXPECT_DOUBLE_EQ(c.motions[0].awas->law_period, 1.5);
  EXPECT_DOUBLE_EQ(c.motions[0].awas->law_ramp, 3.0);
}

TEST(AwasInput, BadInputIsRefusedNamingTheElement) {
  expect_refusals(
      {
          {piston(
               R"(<awas_zsurf><swl value="0.5" /><gaugex value="0.05" valuedp="5" /></awas_zsurf>)"),
           "exactly one of value, valueh, valuedp"},
          {piston(R"(<awas_zsurf><swl value="0.5" /><startawas value="1" /></awas_zsurf>)"),
           "after the paddle's ramp, at t >= 2.4"},
          {piston(R"(<awas_zsurf><swl value="0.5" /><elevation value="3" /></awas_zsurf>)"),
           "must be 1 or 2"},
          {piston(R"(<awas_zsurf><swl value="0.5" /><correction coefstroke="0.5" coefperiod="1" />
          </awas_zsurf>)"),
           "coefstroke"},
          {piston(R"(<awas_zsurf><swl value="0.5" /><correction powerfunc="0.5" /></awas_zsurf>)"),
           "powerfunc"},
          {piston(R"(<awas_zsurf><gaugex value="0.05" /></awas_zsurf>)"), "<swl>"},
          {piston(
               R"(<awas_zsurf><swl value="0.5" /><gaugezmin value="0.4" /><gaugezmax value="0.2" />
          </awas_zsurf>)"),
           "above gaugezmin"},
          {piston(R"(<awas_zsurf><swl value="0.5" /><gain value="2" /></awas_zsurf>)"),
           "not supported in <awas_zsurf>"},
          {piston(R"(<awas_zsurf><swl value="0.5" /></awas_zsurf>)",
                  R"(<pistondir x="0" y="1" z="0" />)"),
           "along +x"},
          {R"(<flap><mkbound value="10" /><depth value="0.5" /><flapaxis0 x="0" y="0" z="0" />
          <flapaxis1 x="0" y="1" z="0" /><waveheight value="0.05" /><waveperiod value="1.2" />
          <awas_zsurf><swl value="0.5" /></awas_zsurf></flap>)",
           "AWAS is for pistons only"},
      },
      [](const std::string& p) { return tank(p).read(); });
}

}  // namespace
}  // namespace wavetank::solver::test
