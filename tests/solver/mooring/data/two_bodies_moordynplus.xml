<?xml version="1.0" encoding="UTF-8" ?>
<!-- Case (e) of README.md (two_bodies_moordyn.txt, MoorDyn v2 deck) in DualSPHysics's
     MoorDynPlus dialect: a 50 m chain between body 1 (centre (-20, 0, -6)) and body 2
     (centre (20, 0, -4)), its ends on two <vesselconnection>. The lower end (body 1's) is
     node 0, as in MoorDynPlus's ILine::ConfigLine, whatever the order written.
     Gravity 9.81 m/s^2 and rho_w 1025 kg/m^3 come from the case (MooringReadContext). -->
<moorings>
  <mooredfloatings>
    <floating mkbound="1"/>
    <floating mkbound="2"/>
  </mooredfloatings>
  <moordynplus>
    <solverOptions>
      <waterDepth value="20"/>
      <kBot value="3.0e6"/>
      <cBot value="3.0e5"/>
      <dtM value="1e-4" auto="false"/>
      <frictionCoefficient value="0.5"/>
    </solverOptions>
    <bodies>
      <body ref="1"/>
      <body ref="2"/>
    </bodies>
    <lines>
      <line>
        <vesselconnection bodyref="2" x="20.0" y="0.0" z="-4.0"/>
        <vesselconnection bodyref="1" x="-20.0" y="0.0" z="-6.0"/>
        <ea value="5.0e8"/>
        <diameter value="0.1"/>
        <massDenInAir value="100.0"/>
        <ba value="-0.8"/>
        <can value="1.0"/>
        <cat value="0.5"/>
        <cdn value="2.4"/>
        <cdt value="1.15"/>
        <length value="50.0"/>
        <segments value="20"/>
      </line>
    </lines>
  </moordynplus>
</moorings>
