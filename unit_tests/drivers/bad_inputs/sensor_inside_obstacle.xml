<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <ParameterList name="Obstacle">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0.6, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.8, 0.5}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Probes">
    <ParameterList name="Pressure Sensors">
      <Parameter name="Names" type="Array(string)" value="{s0, s1}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.6, 0.1, 0.7, 0.1}"/>
      <Parameter name="Normals" type="Array(double)" value="{-1, 0, 0, 1}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
