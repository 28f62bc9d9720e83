<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Probes">
    <ParameterList name="Water Level Gauges">
      <Parameter name="Names" type="Array(string)" value="{g0, g1}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.3, 1.04}"/>
      <Parameter name="Top" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
