<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Probes"><ParameterList name="Pressure Sensors"><Parameter name="Names" type="Array(string)" value="{a, b}"/><Parameter name="Positions" type="Array(double)" value="{0.1, 0.2, 0.3}"/><Parameter name="Normals" type="Array(double)" value="{0, 1, 0, 1}"/></ParameterList></ParameterList>
</ParameterList>
