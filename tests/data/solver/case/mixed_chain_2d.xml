<?xml version="1.0" encoding="UTF-8" ?>
<!-- A 2D tank whose paddle (mkbound 10) follows a DualSPHysics motion chain that mixes
     translations and turns about different axes, with an mvcir in the loop, written for the
     tests in DualSPHysics's XML (GenCase_CaseTemplate.xml's <motion> syntax). From 0.01 s:
     0.1 s of mvrect, 0.15 s of mvrot about the y axis through (-0.03, 0, 0.25), 0.1 s of mvcir
     carrying the ref (-0.03, 0, 0.3) round that axis, 0.15 s of mvrotace about -y through the
     origin continuing the mvcir's rate (no velini), a 0.05 s wait, and again. -->
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81" />
      <rhop0 value="1000" />
      <hswl value="0" auto="true" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="0" auto="true" />
      <coefh value="1.2" />
      <cflnumber value="0.2" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="10" />
    <geometry>
      <definition dp="0.02">
        <pointmin x="-0.5" y="0" z="-0.5" />
        <pointmax x="2" y="0" z="1" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
          <setmkbound mk="10" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-0.06" y="0" z="0" />
            <size x="0.06" y="0" z="0.5" />
          </drawbox>
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>bottom | right</boxfill>
            <point x="-0.2" y="0" z="0" />
            <size x="1.2" y="0" z="0.6" />
          </drawbox>
          <setmkfluid mk="0" />
          <fillbox x="0.5" y="0" z="0.1">
            <modefill>void</modefill>
            <point x="-1" y="0" z="-1" />
            <size x="3" y="0" z="1.3" />
          </fillbox>
        </mainlist>
      </commands>
    </geometry>
    <motion>
      <objreal ref="10">
        <begin mov="1" start="0.01" />
        <mvrect id="1" duration="0.1" next="2">
          <vel x="0.05" y="0" z="0.02" />
        </mvrect>
        <mvrot id="2" duration="0.15" anglesunits="degrees" next="3">
          <vel ang="40" />
          <axisp1 x="-0.03" y="0" z="0.25" />
          <axisp2 x="-0.03" y="1" z="0.25" />
        </mvrot>
        <mvcir id="3" duration="0.1" anglesunits="degrees" next="4">
          <vel ang="-60" />
          <ref x="-0.03" y="0" z="0.3" />
          <axisp1 x="-0.03" y="0" z="0.25" />
          <axisp2 x="-0.03" y="1" z="0.25" />
        </mvcir>
        <mvrotace id="4" duration="0.15" anglesunits="degrees" next="5">
          <ace ang="100" />
          <axisp1 x="0" y="0" z="0" />
          <axisp2 x="0" y="-1" z="0" />
        </mvrotace>
        <wait id="5" duration="0.05" next="1" />
      </objreal>
    </motion>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="TimeMax" value="0.05" />
      <parameter key="TimeOut" value="0.01" />
    </parameters>
  </execution>
</case>
