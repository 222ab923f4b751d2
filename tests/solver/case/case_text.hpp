// Builds small case documents for the reader tests: a complete <case> around the given
// definition, drawing commands and extra sections.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "wavetank/solver/case/read_case.hpp"

namespace wavetank::solver::test {

struct CaseText {
  std::string definition = R"(<definition dp="0.1"><pointmin x="-1" y="0" z="-1" />
        <pointmax x="3" y="0" z="3" /></definition>)";
  // The hand counts of these tests are for GenCase's full draw mode; GenCase's own default
  // (solid) is tested against its outputs in test_gencase_suite.cpp.
  std::string draw_mode = "<setdrawmode mode=\"full\" />";
  std::string commands;       // inside <mainlist>, after draw_mode
  std::string lists;          // <list> elements beside <mainlist>
  std::string casedef_extra;  // e.g. <motion>, <normals>
  std::string special;        // inside <special>
  std::string parameters = R"(<parameter key="TimeMax" value="1" />
        <parameter key="TimeOut" value="0.1" />)";
  std::string constants = R"(<gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" />
        <hswl value="1" auto="false" /><gamma value="7" />
        <speedsystem value="0" auto="true" /><coefsound value="20" />
        <speedsound value="0" auto="true" /><coefh value="1.0" /><cflnumber value="0.2" />)";

  /// hswl auto (the fluid's height) instead of the fixed 1 m.
  CaseText& auto_hswl() {
    const auto at = constants.find("<hswl value=\"1\" auto=\"false\" />");
    constants.replace(at, 31, "<hswl value=\"0\" auto=\"true\" />");
    return *this;
  }

  std::string str() const {
    return "<?xml version=\"1.0\"?>\n<case>\n<casedef>\n<constantsdef>" + constants +
           "</constantsdef>\n<mkconfig boundcount=\"240\" fluidcount=\"10\" />\n<geometry>\n" +
           definition + "\n<commands>" + lists + "<mainlist>\n" + draw_mode + commands +
           "\n</mainlist></commands>\n</geometry>\n" + casedef_extra +
           "\n</casedef>\n<execution>\n<special>" + special + "</special>\n<parameters>" +
           parameters + "</parameters>\n</execution>\n</case>\n";
  }
  Case read() const { return read_case_text(str(), "test.xml"); }
};

/// Reads each case (text, what its error must say) with `read` and expects an error naming
/// test.xml and saying it (the bad-input tables of the reader's tests).
template <class Read>
void expect_refusals(const std::vector<std::pair<std::string, std::string>>& cases, Read read) {
  for (const auto& [text, says] : cases) {
    SCOPED_TRACE(text);
    try {
      (void)read(text);
      ADD_FAILURE() << "accepted";
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("test.xml:"), std::string::npos) << what;
      EXPECT_NE(what.find(says), std::string::npos) << what;
    }
  }
}

inline std::size_t count_kind(const Case& c, ParticleKind k) {
  std::size_t n = 0;
  for (ParticleKind x : c.particles.kind) n += x == k ? 1 : 0;
  return n;
}

/// A 3D definition of spacing 0.1 m from (-1,-1,-1) to (3,3,3).
inline const char* kDef3D = R"(<definition dp="0.1"><pointmin x="-1" y="-1" z="-1" />
        <pointmax x="3" y="3" z="3" /></definition>)";

/// A 2D tank: a paddle (mkbound 10, a moving boundary with <mvnull>) at x = -0.2..0 m, the
/// bottom (mkbound 0) 0..2 m, water 0.5 m deep.
inline CaseText paddle_tank() {
  CaseText t;
  t.commands = R"(<setmkbound mk="10" /><drawbox><boxfill>solid</boxfill>
      <point x="-0.2" y="0" z="0" /><size x="0.2" y="0" z="1" /></drawbox>
      <setmkbound mk="0" /><drawbox><boxfill>bottom | right</boxfill>
      <point x="-0.2" y="0" z="0" /><size x="2.2" y="0" z="1" /></drawbox>
      <setmkfluid mk="0" /><fillbox x="0.5" y="0" z="0.2"><modefill>void</modefill>
      <point x="-1" y="0" z="-1" /><size x="4" y="0" z="1.55" /></fillbox>)";
  t.casedef_extra = R"(<motion><objreal ref="10"><begin mov="1" start="0" /><mvnull id="1" />
      </objreal></motion>)";
  return t;
}

}  // namespace wavetank::solver::test
