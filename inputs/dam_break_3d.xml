<!-- SPHERIC test case 2 (Kleefsman et al. 2005, MARIN): 3D dam break against
     a box. Axes: x = 0 at the downstream (initially dry) end wall, y across,
     z up. Tank 3.22 x 1.0 x 1.0 m; water column x in [1.992, 3.22], 0.55 m
     high; box x in [0.6635, 0.8245], y in [0.2985, 0.7015], 0.161 m high.
     Sensors P1-P4 on the box face that looks at the water (x = 0.8245) at
     z = 0.021, 0.061, 0.101, 0.141; P5-P8 on the box top at x = 0.8245 -
     0.021, 0.061, 0.101, 0.141; all on the centre line y = 0.5 (as
     AQUAgpusph places them; the SPHERIC drawing puts them 0.176 from one
     side edge of the box). Gauges H1-H4 at x = 0.496, 0.992, 1.488, 2.638 on
     y = 0.5. Experiment: verification/data/spheric_tc2.
     Default dx = 0.55/12 (about 20,000 particles, minutes on 2 cores); the
     SPHERIC reference resolution is "Scene/Particle Spacing=0.0183333"
     (0.55/30, about 2.6e5 particles).
       mpirun -np 2 build/drivers/nami inputs/dam_break_3d.xml -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.0458333"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{3.22, 1.0, 1.0}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{1.992, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3.22, 1.0, 0.55}"/>
    </ParameterList>
    <ParameterList name="Obstacle">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0.6635, 0.2985, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.8245, 0.7015, 0.161}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="2.0"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.2, -0.2, -0.2}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{3.42, 1.2, 1.6}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Sample Interval" type="double" value="0.001"/>
    <Parameter name="Reference Height" type="double" value="0.55"/>
    <ParameterList name="Pressure Sensors">
      <Parameter name="Names" type="Array(string)" value="{P1, P2, P3, P4, P5, P6, P7, P8}"/>
      <Parameter name="Positions" type="Array(double)"
                 value="{0.8245, 0.5, 0.021, 0.8245, 0.5, 0.061, 0.8245, 0.5, 0.101, 0.8245, 0.5, 0.141,
                         0.8035, 0.5, 0.161, 0.7635, 0.5, 0.161, 0.7235, 0.5, 0.161, 0.6835, 0.5, 0.161}"/>
      <Parameter name="Normals" type="Array(double)"
                 value="{1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}"/>
    </ParameterList>
    <ParameterList name="Water Level Gauges">
      <Parameter name="Names" type="Array(string)" value="{H1, H2, H3, H4}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.496, 0.5, 0.992, 0.5, 1.488, 0.5, 2.638, 0.5}"/>
      <Parameter name="Bottom" type="double" value="0"/>
      <Parameter name="Top" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/dam_break_3d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.05"/>
  </ParameterList>
</ParameterList>
