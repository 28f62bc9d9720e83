<!-- A solitary wave made by a piston wave maker (Goring 1978) in a flat flume,
     d = 0.1 m, H = 0.02 m (H/d = 0.2), at d/dx = 20:
       mpirun -np 2 build/drivers/nami inputs/tsunami/piston_flume_2d.xml
     The flume's left wall is the piston (Boundaries/Moving Wall): it moves
     its stroke S = 2 H tanh(3.8) / (d k) = 0.103 m, k = sqrt(3 H / 4 d^3),
     in 1.9 s, the crest leaving it at t = 0.95 s, x = S / 2. Tsunami gauges
     G1-G3 at 5, 10 and 15 d from there read eta; the analytic wave has
     height H and celerity c = sqrt(g (d + H)) = 1.085 m/s
     (verification/cases/piston_flume). The far wall, 3.5 m away, sees the
     wave after the run ends. -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{3.5, 0.2}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3.5, 0.1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="Moving Wall">
      <Parameter name="Enabled" type="bool" value="true"/>
      <!-- the tank's left wall above the floor: its wall and dummy layers, not the floor's corner block -->
      <Parameter name="Region Lower Corner" type="Array(double)" value="{-0.1, 0}"/>
      <Parameter name="Region Upper Corner" type="Array(double)" value="{0, 0.3}"/>
      <Parameter name="Direction" type="Array(double)" value="{1, 0}"/>
      <Parameter name="Motion" type="string" value="Solitary Wave Paddle"/>
      <Parameter name="Wave Height" type="double" value="0.02"/>
      <Parameter name="Water Depth" type="double" value="0.1"/>
      <Parameter name="Start Time" type="double" value="0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <!-- Fickian shifting, interior particles only (doc/theory.md, section 2):
         without it the still water is not still (verification/findings.md,
         "Lake at rest on terrain"). -->
    <Parameter name="Particle Shifting" type="string" value="Fickian"/>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="2.8"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{3.6, 0.3}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Sample Interval" type="double" value="0.01"/>
    <ParameterList name="Tsunami Gauges">
      <Parameter name="Names" type="Array(string)" value="{G1, G2, G3}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.5516, 1.0516, 1.5516}"/>
      <Parameter name="Still Water Level" type="double" value="0.1"/>
      <Parameter name="Top" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/piston_flume_2d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.1"/>
    <Parameter name="Progress Interval" type="int" value="1000"/>
  </ParameterList>
</ParameterList>
