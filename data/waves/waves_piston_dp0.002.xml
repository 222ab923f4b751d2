<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Wave-generation validation flume: the 2D nanoCIEM flume (d = 0.13 m) with the piston paddle,
  dp = 0.002 m. Written by data/waves/make_cases.py from data/flume2d/make_cases.py; see
  data/waves/README.md.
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
      <definition dp="0.002" units_comment="metres (m)">
        <pointmin x="-1" y="0" z="-1" />
        <pointmax x="4.4224" y="0" z="1" />
      </definition>
      <commands>
        <list name="GeometryForNormals">
          <setactive drawpoints="0" drawshapes="1" />
          <setmkbound mk="0" />
          <drawextrude closed="false">
            <extrude x="0" y="2" z="0" />
            <point x="-0.2" y="-1" z="-0.13" />
            <point x="1.1" y="-1" z="-0.13" />
            <point x="3.9224" y="-1" z="0.05" />
            <layers vdp="0.5" />
          </drawextrude>
          <shapeout file="hdp" />
        </list>
        <mainlist>
          <runlist name="GeometryForNormals" />
          <setdrawmode mode="full" />
          <!-- Piston (mkbound 10), face at x = 0 -->
          <setmkbound mk="10" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#0-5*Dp" y="-1" z="-0.13" />
            <size x="#5*Dp" y="2" z="0.3" />
          </drawbox>
          <!-- Flat bottom and 1:15.68 beach, 5 layers of boundary particles -->
          <setmkbound mk="0" />
          <drawextrude closed="false">
            <extrude x="0" y="2" z="0" />
            <point x="-0.2" y="-1" z="-0.13" />
            <point x="1.1" y="-1" z="-0.13" />
            <point x="3.9224" y="-1" z="0.05" />
            <layers vdp="0,-1,-2,-3,-4" />
          </drawextrude>
          <!-- Water up to z = 0 (the fill keeps the nodes strictly inside its box, whose top at z = Dp rounds to the node above z = 0) -->
          <setmkfluid mk="0" />
          <fillbox x="0.5" y="0" z="-0.05">
            <modefill>void</modefill>
            <point x="-1" y="-1" z="-1" />
            <size x="5.4224" y="2" z="#1+Dp" />
          </fillbox>
          <shapeout file="" reset="true" />
        </mainlist>
      </commands>
    </geometry>
    <normals>
      <distanceh value="2.0" />
      <geometryfile file="[CaseName]_hdp_Actual.vtk" />
    </normals>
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
          <waveorder value="2" comment="Madsen (1971) 2nd-order piston motion" />
          <depth value="0.13" />
          <pistondir x="1" y="0" z="0" />
          <waveheight value="0.0267" />
          <waveperiod value="0.9" />
          <ramp value="1" />
        </piston>
      </wavepaddles>
      <initialize>
        <boundnormal_plane mkbound="10">
          <point auto="true" />
          <normal x="1" y="0" z="0" />
          <maxdisth v="0" />
        </boundnormal_plane>
      </initialize>
      <damping>
        <!-- Our addition: damping over the upper beach, from 4 cm depth to the shoreline -->
        <dampingzone>
          <limitmin x="2.5112" y="0" z="0" />
          <limitmax x="3.1384" y="0" z="0" />
          <overlimit value="1" />
          <redumax value="100" />
          <factorxyz x="1" y="1" z="1" />
        </dampingzone>
      </damping>
      <gauges>
        <swl name="eta_x1.035">
          <pointdp coefdp="0.5" />
          <point0 x="1.035" y="0" z="-0.10" />
          <point2 x="1.035" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.05">
          <pointdp coefdp="0.5" />
          <point0 x="0.05" y="0" z="-0.10" />
          <point2 x="0.05" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.10">
          <pointdp coefdp="0.5" />
          <point0 x="0.10" y="0" z="-0.10" />
          <point2 x="0.10" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.20">
          <pointdp coefdp="0.5" />
          <point0 x="0.20" y="0" z="-0.10" />
          <point2 x="0.20" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.30">
          <pointdp coefdp="0.5" />
          <point0 x="0.30" y="0" z="-0.10" />
          <point2 x="0.30" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.40">
          <pointdp coefdp="0.5" />
          <point0 x="0.40" y="0" z="-0.10" />
          <point2 x="0.40" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.50">
          <pointdp coefdp="0.5" />
          <point0 x="0.50" y="0" z="-0.10" />
          <point2 x="0.50" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.60">
          <pointdp coefdp="0.5" />
          <point0 x="0.60" y="0" z="-0.10" />
          <point2 x="0.60" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.65">
          <pointdp coefdp="0.5" />
          <point0 x="0.65" y="0" z="-0.10" />
          <point2 x="0.65" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.70">
          <pointdp coefdp="0.5" />
          <point0 x="0.70" y="0" z="-0.10" />
          <point2 x="0.70" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.80">
          <pointdp coefdp="0.5" />
          <point0 x="0.80" y="0" z="-0.10" />
          <point2 x="0.80" y="0" z="0.08" />
        </swl>
        <swl name="eta_x0.90">
          <pointdp coefdp="0.5" />
          <point0 x="0.90" y="0" z="-0.10" />
          <point2 x="0.90" y="0" z="0.08" />
        </swl>
        <velocity name="vel_x1.035_z-0.05">
          <point x="1.035" y="0" z="-0.05" />
        </velocity>
      </gauges>
    </special>
    <parameters>
      <parameter key="Boundary" value="2" comment="mDBC" />
      <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
      <parameter key="Kernel" value="2" comment="Wendland" />
      <parameter key="ViscoTreatment" value="2" comment="Laminar + SPS" />
      <parameter key="Visco" value="1e-6" comment="water, m^2/s" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="3" comment="Fourtakas (full)" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="0" />
      <parameter key="CoefDtMin" value="0.05" />
      <parameter key="DtIni" value="0" />
      <parameter key="DtMin" value="0" />
      <parameter key="DtFixed" value="0" />
      <parameter key="TimeMax" value="8" units_comment="seconds" />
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
