<!-- A solitary wave brought in by the inflow boundary from its surface
     elevation eta(t) alone, in a flat flume, d = 0.1 m, H = 0.02 m
     (H/d = 0.2), at d/dx = 20:
       mpirun -np 2 build/drivers/nami inputs/tsunami/inflow_solitary_2d.xml
     inflow_solitary_series.txt (from inflow_solitary_series.py) holds
     eta(t) = H sech^2(k c (t - t_c)) at the plane x = 0, the crest passing
     at t_c = 0.904 s; the inflow takes u = eta sqrt(g / (d + eta)).
     Tsunami gauges G1-G3 at 5, 10 and 15 d from the plane read eta; the
     analytic wave has height H and celerity c = sqrt(g (d + H)) =
     1.085 m/s (verification/cases/inflow_solitary), as the piston's
     (piston_flume_2d.xml). The far wall, 3.5 m away, sees the wave after
     the run ends. -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{-0.1, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{3.5, 0.2}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3.5, 0.1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="Inflow">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Position" type="double" value="0"/>
      <Parameter name="Side" type="int" value="1"/>
      <Parameter name="Bed Elevation" type="double" value="0"/>
      <Parameter name="Still Water Level" type="double" value="0.1"/>
      <Parameter name="Series File" type="string" value="inputs/tsunami/inflow_solitary_series.txt"/>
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
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.2, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{3.6, 0.3}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Sample Interval" type="double" value="0.01"/>
    <ParameterList name="Tsunami Gauges">
      <Parameter name="Names" type="Array(string)" value="{G1, G2, G3}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.5, 1.0, 1.5}"/>
      <Parameter name="Still Water Level" type="double" value="0.1"/>
      <Parameter name="Top" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/inflow_solitary_2d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.1"/>
    <Parameter name="Progress Interval" type="int" value="1000"/>
  </ParameterList>
</ParameterList>
