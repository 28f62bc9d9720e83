<!-- The consumer's check: a still water column of H = 0.3 m in a 0.6 m wide
     tank (the repository's inputs/hydrostatic_2d.xml at dx = 0.015 m), run
     for 1 s by the scheme that the Scheme/Name override chooses. -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.015"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{0.6, 0.45}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.3}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="1.0"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.7, 0.6}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Sample Interval" type="double" value="0.01"/>
    <ParameterList name="Pressure Sensors">
      <Parameter name="Names" type="Array(string)" value="{bottom_centre, side_mid}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.3, 0, 0, 0.15}"/>
      <Parameter name="Normals" type="Array(double)" value="{0, 1, 1, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshot Interval" type="double" value="0"/>
  </ParameterList>
</ParameterList>
