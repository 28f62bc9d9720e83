<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Probes">
    <ParameterList name="Pressure Sensors">
      <Parameter name="Names" type="Array(string)" value="{s0, s1}"/>
      <Parameter name="Positions" type="Array(double)" value="{1, 0.1, 1, 0.2}"/>
      <Parameter name="Normals" type="Array(double)" value="{-1, 0, 1, 0}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
