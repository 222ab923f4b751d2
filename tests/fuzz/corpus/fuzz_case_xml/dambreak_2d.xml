<?xml version="1.0" encoding="UTF-8" ?>
<!-- A 2D dam break with the geometry of DualSPHysics's example
     examples/others/GaugeSystem/GSwl_Dam2d.xml (GenCase4 v4.0.059), written anew for the tests.
     GenCase's own output: np=5501 = 501 fixed (mk 11) + 5000 fluid (mk 1);
     h = 2.8284271247E-002 m, B = 1.1099314286E+006 Pa, massfluid = 4.0E-001 kg. -->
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
      <coefh value="1.0" />
      <cflnumber value="0.2" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="10" />
    <geometry>
      <definition dp="0.02">
        <pointmin x="-1" y="0" z="-1" />
        <pointmax x="4.5" y="0" z="3.5" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="-1" z="0" />
            <size x="1" y="2" z="2" />
          </drawbox>
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>bottom | left | right | front | back</boxfill>
            <point x="0" y="-1" z="0" />
            <size x="4" y="2" z="3" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
  </casedef>
  <execution>
    <special>
      <gauges>
        <swl name="Swl_x09">
          <pointdp coefdp="0.5" />
          <point0 x="0.9" y="0" z="0" />
          <point2 x="0.9" y="0" z="2.1" />
        </swl>
        <velocity name="v1">
          <point x="1.0" y="0" z="0.1" />
        </velocity>
      </gauges>
    </special>
    <parameters>
      <parameter key="Kernel" value="2" />
      <parameter key="TimeMax" value="0.72" />
      <parameter key="TimeOut" value="0.01" />
      <simulationdomain>
        <posmin x="default" y="default" z="default" />
        <posmax x="default" y="default" z="default + 50%" />
      </simulationdomain>
    </parameters>
  </execution>
</case>
