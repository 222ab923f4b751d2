<?xml version="1.0" encoding="UTF-8" ?>
<case>
<casedef>
<constantsdef><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" />
<hswl value="1" auto="false" /><gamma value="7" />
<speedsystem value="0" auto="true" /><coefsound value="20" />
<speedsound value="0" auto="true" /><coefh value="1.0" /><cflnumber value="0.2" /></constantsdef>
<mkconfig boundcount="240" fluidcount="10" />
<geometry>
<definition dp="0.01"><pointmin x="0" y="0" z="0" /><pointmax x="0.2" y="0.2" z="0.2" /></definition>
<commands><mainlist>
<setdrawmode mode="full" />
<setmkbound mk="0" /><drawpoint x="0.05" y="0.05" z="0.05" />
<redrawnear times="2" targettp="void" bordertp="bound" bordermk="0" />
<setmkbound mk="1" /><drawbox><boxfill>solid</boxfill><point x="0.12" y="0.12" z="0.12" /><size x="0.03" y="0.03" z="0.03" /></drawbox>
<setmkfluid mk="0" /><redrawnearbox times="4" targettp="void" bordertp="bound"><point x="0.1" y="0.1" z="0.1" /><size x="0.095" y="0.07" z="0.06" /></redrawnearbox>
</mainlist></commands>
</geometry>

</casedef>
<execution>
<special></special>
<parameters><parameter key="TimeMax" value="1" />
<parameter key="TimeOut" value="0.1" /></parameters>
</execution>
</case>
