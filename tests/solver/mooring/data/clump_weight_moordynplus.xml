<?xml version="1.0" encoding="UTF-8" ?>
<!-- Case (d) of README.md (clump_weight_moordyn.txt, MoorDyn v2 deck) in DualSPHysics's
     MoorDynPlus dialect: a 1000 kg, 0.1 m^3 clump (CdA 0.5 m^2, Ca 1) on a free connect point
     between two chains, anchor - 30 m - clump - 35 m - fairlead on body 1 (centre (0, 0, -5)).
     Gravity 9.81 m/s^2 and rho_w 1025 kg/m^3 come from the case (MooringReadContext). -->
<moorings>
  <mooredfloatings>
    <floating mkbound="1"/>
  </mooredfloatings>
  <moordynplus>
    <solverOptions>
      <waterDepth value="20"/>
      <freesurface value="0"/>
      <kBot value="3.0e6"/>
      <cBot value="3.0e5"/>
      <dtM value="1e-4" auto="false"/>
      <frictionCoefficient value="0.5"/>
      <fricDamp value="200"/>
      <statDynFricScale value="1.0"/>
    </solverOptions>
    <bodies>
      <body ref="1"/>
    </bodies>
    <connects>
      <connect conref="1" x="-32.0" y="0.0" z="-17.0" M="1000" V="0.1">
        <coeffini cda="0.5" ca="1.0"/>
      </connect>
    </connects>
    <lines>
      <linedefault>
        <ea value="5.0e8"/>
        <diameter value="0.1"/>
        <massDenInAir value="100.0"/>
        <ba value="-0.8"/>
        <can value="1.0"/>
        <cat value="0.5"/>
        <cdn value="2.4"/>
        <cdt value="1.15"/>
        <segments value="15"/>
      </linedefault>
      <line>
        <fixconnection x="-60.0" y="0.0" z="-20.0"/>
        <connect conref="1"/>
        <length value="30.0"/>
      </line>
      <line>
        <connect conref="1"/>
        <vesselconnection bodyref="1" x="0.0" y="0.0" z="-5.0"/>
        <length value="35.0"/>
      </line>
    </lines>
  </moordynplus>
</moorings>
