<?xml version="1.0" encoding="UTF-8" ?>
<case>
<casedef>
<constantsdef><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" />
<hswl value="1" auto="false" /><gamma value="7" />
<speedsystem value="0" auto="true" /><coefsound value="20" />
<speedsound value="0" auto="true" /><coefh value="1.0" /><cflnumber value="0.2" /></constantsdef>
<mkconfig boundcount="240" fluidcount="10" />
<geometry>
<definition dp="0.01"><pointmin x="-0.05" y="0" z="-0.05" /><pointmax x="0.65" y="0" z="0.4" /></definition>
<commands><mainlist>
<setdrawmode mode="full" />
<setmkbound mk="0" /><drawline><point x="0" y="0" z="0.3" /><point x="0" y="0" z="0" /></drawline>
<setmkbound mk="1" /><drawline><point x="0" y="0" z="0" /><point x="0.2" y="0" z="0" /></drawline>
<drawline><point x="0.22" y="0" z="0" /><point x="0.4" y="0" z="0.08" /></drawline>
<drawline><point x="0.42" y="0" z="0.08" /><point x="0.6" y="0" z="0.08" /></drawline>
<drawline><point x="0.6" y="0" z="0.08" /><point x="0.6" y="0" z="0.3" /></drawline>
<setmkbound mk="2" /><redrawnear times="1" targettp="void" bordertp="bound" bordermk="1" />
<setmkfluid mk="0" /><fillbox x="0.3" y="0" z="0.15"><modefill>void</modefill><point x="0" y="-1" z="0" /><size x="0.6" y="2" z="0.25" /></fillbox>
<setmkfluid mk="1" /><drawbox><boxfill>solid</boxfill><point x="0.1" y="-1" z="0.1" /><size x="0.05" y="2" z="0.05" /></drawbox>
<redrawnear times="3" targettp="fluid" targetmk="0" bordertp="fluid" bordermk="1" />
<setmkvoid /><redrawnear targettp="bound" targetmk="2" bordertp="fluid" bordermk="1" />
</mainlist></commands>
</geometry>

</casedef>
<execution>
<special></special>
<parameters><parameter key="TimeMax" value="1" />
<parameter key="TimeOut" value="0.1" /></parameters>
</execution>
</case>
