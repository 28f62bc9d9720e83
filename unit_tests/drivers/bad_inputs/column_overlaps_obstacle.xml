<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.5, 0.5}"/>
    </ParameterList>
    <ParameterList name="Obstacle">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0.4, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.2}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
