<?xml version="1.0" encoding="UTF-8" ?>
<!--
  A closed 2D flume with an absorbing piston (AWAS), dp = 0.02 m: water 0.2 m deep, the
  piston's face at x = 0, a vertical wall at x = 1.5 m. The piston makes three periods of a
  regular wave (H = 0.02 m, T = 1.2 s) and stops; the wall reflects them back. With
  <awas_zsurf> the piston absorbs what comes back; with active="false" the flume keeps
  sloshing. data/awas/README.md says how it is used.
-->
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
      <rho0 value="1000" units_comment="kg/m^3" />
      <hswl value="0" auto="true" units_comment="metres (m)" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="0" auto="true" />
      <coefh value="1.5" comment="h = coefh*sqrt(2*dp^2) in 2D" />
      <cflnumber value="0.2" />
    </constantsdef>
    <mkconfig boundcount="230" fluidcount="9" />
    <geometry>
      <definition dp="0.02" units_comment="metres (m)">
        <pointmin x="-1" y="0" z="-1" />
        <pointmax x="3" y="0" z="1" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
          <!-- Piston (mkbound 10), four columns, face at x = 0 -->
          <setmkbound mk="10" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-0.06" y="0" z="-0.26" />
            <size x="0.06" y="0" z="0.46" />
          </drawbox>
          <!-- Bottom and far wall (mkbound 0), four layers each -->
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-0.12" y="0" z="-0.32" />
            <size x="1.74" y="0" z="0.1" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="1.5" y="0" z="-0.22" />
            <size x="0.12" y="0" z="0.42" />
          </drawbox>
          <!-- Water up to z = 0 -->
          <setmkfluid mk="0" />
          <fillbox x="0.5" y="0" z="-0.1">
            <modefill>void</modefill>
            <point x="-1" y="0" z="-1" />
            <size x="4" y="0" z="#1+Dp" />
          </fillbox>
        </mainlist>
      </commands>
    </geometry>
    <motion>
      <objreal ref="10">
        <begin mov="1" start="0" />
        <mvnull id="1" />
      </objreal>
    </motion>
  </casedef>
  <execution>
    <special>
      <wavepaddles>
        <piston>
          <mkbound value="10" />
          <waveorder value="2" />
          <start value="0" />
          <duration value="3.6" comment="three periods, then the piston only absorbs" />
          <depth value="0.2" />
          <pistondir x="1" y="0" z="0" />
          <waveheight value="0.02" />
          <waveperiod value="1.2" />
          <phase value="0" />
          <ramp value="1" />
          <awas_zsurf active="true">
            <startawas value="1.2" />
            <swl value="0" />
            <elevation value="2" />
            <gaugex valuedp="5" />
            <gaugey value="0" />
            <gaugezmin value="-0.15" />
            <gaugezmax value="0.1" />
            <gaugedp value="0.25" />
            <limitace value="2" />
          </awas_zsurf>
        </piston>
      </wavepaddles>
      <gauges>
        <swl name="eta_x0.75">
          <pointdp coefdp="0.5" />
          <point0 x="0.75" y="0" z="-0.15" />
          <point2 x="0.75" y="0" z="0.1" />
        </swl>
        <swl name="eta_x0.30">
          <pointdp coefdp="0.5" />
          <point0 x="0.30" y="0" z="-0.15" />
          <point2 x="0.30" y="0" z="0.1" />
        </swl>
      </gauges>
    </special>
    <parameters>
      <parameter key="Boundary" value="1" comment="DBC" />
      <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
      <parameter key="Kernel" value="2" comment="Wendland" />
      <parameter key="ViscoTreatment" value="1" comment="Artificial" />
      <parameter key="Visco" value="0.01" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="3" comment="Fourtakas (full)" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="0" />
      <parameter key="CoefDtMin" value="0.05" />
      <parameter key="DtIni" value="0" />
      <parameter key="DtMin" value="0" />
      <parameter key="DtFixed" value="0" />
      <parameter key="TimeMax" value="9" units_comment="seconds" />
      <parameter key="TimeOut" value="0.02" units_comment="seconds" />
      <parameter key="PartsOutMax" value="1" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <simulationdomain>
        <posmin x="default" y="default" z="default" />
        <posmax x="default" y="default" z="default + 0.1" />
      </simulationdomain>
    </parameters>
  </execution>
</case>
