<!-- Lobovsky et al. (2014) dam break, H = 0.3 m (2D section): a 0.6 m wide,
     0.3 m high water column against the left wall of a 1.61 m tank; pressure
     sensors 1-4 on the right wall at y = 3, 15, 30, 80 mm; water-level gauges
     H1-H4. Experiment: verification/data/lobovsky2014_h300 (t sqrt(g/H), p/(rho g H)).
     Default resolution H/dx = 40 (dx = 7.5 mm, about 4,300 particles).
       mpirun -np 2 build/drivers/nami inputs/dam_break_2d.xml
     Set "Scheme/Name=ISPH" for the semi-implicit scheme and
     "Scene/Particle Spacing=0.00375" for H/dx = 80 (README). -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.0075"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{1.61, 0.6}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.3}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <!-- The sub-particle-scale eddy viscosity of ISPH's LES closure: without
         it the post-impact plateau at sensor 1 is 39 % high (doc/theory.md). -->
    <Parameter name="Turbulence Model" type="string" value="Smagorinsky"/>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <!-- t sqrt(g/H) = 7 -->
    <Parameter name="End Time" type="double" value="1.225"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{1.72, 1.0}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Sample Interval" type="double" value="0.0005"/>
    <Parameter name="Reference Height" type="double" value="0.3"/>
    <ParameterList name="Pressure Sensors">
      <Parameter name="Names" type="Array(string)" value="{sensor_1, sensor_2, sensor_3, sensor_4}"/>
      <Parameter name="Positions" type="Array(double)" value="{1.61, 0.003, 1.61, 0.015, 1.61, 0.030, 1.61, 0.080}"/>
      <Parameter name="Normals" type="Array(double)" value="{-1, 0, -1, 0, -1, 0, -1, 0}"/>
    </ParameterList>
    <ParameterList name="Water Level Gauges">
      <Parameter name="Names" type="Array(string)" value="{H1, H2, H3, H4}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.3, 0.865, 1.114, 1.3625}"/>
      <Parameter name="Bottom" type="double" value="0"/>
      <Parameter name="Top" type="double" value="0.6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/dam_break_2d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.025"/>
  </ParameterList>
</ParameterList>
