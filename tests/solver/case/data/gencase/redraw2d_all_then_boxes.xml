<?xml version="1.0" encoding="UTF-8" ?>
<case>
<casedef>
<constantsdef><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" />
<hswl value="1" auto="false" /><gamma value="7" />
<speedsystem value="0" auto="true" /><coefsound value="20" />
<speedsound value="0" auto="true" /><coefh value="1.0" /><cflnumber value="0.2" /></constantsdef>
<mkconfig boundcount="240" fluidcount="10" />
<geometry>
<definition dp="0.01"><pointmin x="0" y="0" z="0" /><pointmax x="0.4" y="0" z="0.3" /></definition>
<commands><mainlist>
<setdrawmode mode="full" /><setmkbound mk="0" /><redraw />
<setmkfluid mk="0" /><redrawbox mkbound="0"><point x="0.05" y="-1" z="0.05" /><size x="0.1" y="2" z="0.1" /></redrawbox>
<setmkfluid mk="1" /><redrawbox mkbound="0"><point x="0.213" y="-1" z="0.047" /><size x="0.082" y="2" z="0.156" /></redrawbox>
<setmkbound mk="1" /><redrawbox><point x="0.125" y="-1" z="0.2" /><size x="0.2" y="2" z="0.05" /></redrawbox>
</mainlist></commands>
</geometry>

</casedef>
<execution>
<special></special>
<parameters><parameter key="TimeMax" value="1" />
<parameter key="TimeOut" value="0.1" /></parameters>
</execution>
</case>
