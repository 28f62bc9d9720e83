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
    <ParameterList name="Water Level Gauges">
      <Parameter name="Names" type="Array(string)" value="{g0, g1}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.3, 0.7}"/>
      <Parameter name="Top" type="double" value="0.4"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
