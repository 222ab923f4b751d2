// Reader of the <moorings> block of the DualSPHysics case dialect, with its MoorDyn+ /
// MoorDynPlus configuration (<moordyn> or <moordynplus>, inline or file="..."), as documented
// in DualSPHysics doc/xml_format/_FmtXML_MoorDyn.xml and _FmtXML_MoorDynPlus.xml.
//
// <e> is Young's modulus [N/m^2]: MoorDynPlus sets EA = E pi d^2 / 4 (ILine::Setup), so the
// seed's <e value="1.59e9"/> with d = 2 mm gives EA = 4995 N. <ea> gives EA [N] directly; both
// in one line is an error, as in MoorDynPlus. <connects><connect conref x y z M V> declares
// free connection points (coeffini cda, ca), which a line's <connect conref="..."/> attaches
// to; a line with two <vesselconnection> joins two bodies. Of a line's two ends, node 0 (the
// "anchor" end) is chosen as MoorDynPlus's ILine::ConfigLine does. Unknown elements and
// unsupported options (waveKin != 0) are errors naming FILE:LINE:COL and the element.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wavetank/solver/mooring/mooring_config.hpp"

namespace pugi {
class xml_node;
}

namespace wavetank::solver::mooring {

/// What the reader needs from the rest of the case.
struct MooringReadContext {
  std::string source;     ///< the case file's name, for messages
  std::string_view text;  ///< its full text, to turn node offsets into line:column (may be empty)
  std::string base_dir;   ///< folder against which <moordyn file="..."> is resolved
  double gravity = 9.81;  ///< |g| of the case [m/s^2]
  double rho_w = 1000.0;  ///< the case's rho0 [kg/m^3]
  /// Centres (reference points) of the floating bodies, by mkbound: every body a line is
  /// attached to must be here.
  std::vector<MooringBody> bodies;
};

/// Reads `moorings_element` (the <moorings> element). An inactive block (active="false") gives
/// a config without lines.
MooringConfig read_moorings(const pugi::xml_node& moorings_element, const MooringReadContext& ctx);

/// What `wavetank mooring` needs from a whole case file.
struct MooringCase {
  MooringConfig config;
  double time_max = 0.0;           ///< <parameter key="TimeMax"> [s]
  double time_out = 0.0;           ///< <parameter key="TimeOut"> [s]
  std::vector<std::string> notes;  ///< where each body's centre came from
};

/// Reads a case file: rho0 and gravity from <constantsdef>, TimeMax and TimeOut, the
/// <execution><special><moorings> block, and each moored body's centre: `centre` (allowed only
/// when one body is moored), else the floating's <center>, else the one <drawsphere> drawn
/// with that <setmkbound> in <mainlist>; otherwise an error asking for the centre. Messages
/// and notes name the argument as `read_mooring_case(centre)`.
MooringCase read_mooring_case(const std::string& path, const std::optional<Vec3>& centre = {});

}  // namespace wavetank::solver::mooring
