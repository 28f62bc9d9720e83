<!-- A solitary wave (H/d = 0.15, d = 0.1 m) in a flat 5.5 m tank, absorbed by
     a sponge over its last 2 m (verification/cases/sponge_reflection):
       mpirun -np 2 build/drivers/nami verification/cases/sponge_reflection/deck.xml
     Tsunami gauges G1-G3 at x = 1.5, 2.0, 2.5 m read eta; the crest starts at
     x = 1.0 m, so G2 reads it after 10 d of travel. -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{5.5, 0.2}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5.5, 0.1}"/>
    </ParameterList>
    <ParameterList name="Solitary Wave">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Height" type="double" value="0.015"/>
      <Parameter name="Depth" type="double" value="0.1"/>
      <Parameter name="Crest Position" type="double" value="1.0"/>
      <Parameter name="Direction" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="Sponge">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Axis" type="int" value="0"/>
      <Parameter name="Start" type="double" value="3.5"/>
      <Parameter name="End" type="double" value="5.5"/>
      <Parameter name="Strength" type="double" value="10"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="7.0"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{5.6, 0.3}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Sample Interval" type="double" value="0.01"/>
    <ParameterList name="Tsunami Gauges">
      <Parameter name="Names" type="Array(string)" value="{G1, G2, G3}"/>
      <Parameter name="Positions" type="Array(double)" value="{1.5, 2.0, 2.5}"/>
      <Parameter name="Still Water Level" type="double" value="0.1"/>
      <Parameter name="Top" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/sponge_reflection"/>
    <Parameter name="Snapshot Interval" type="double" value="0.5"/>
    <Parameter name="Progress Interval" type="int" value="1000"/>
  </ParameterList>
</ParameterList>
