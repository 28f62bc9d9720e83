<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Boundaries">
    <ParameterList name="Moving Wall">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Region Lower Corner" type="Array(double)" value="{-0.1, 0}"/>
      <Parameter name="Region Upper Corner" type="Array(double)" value="{0, 1}"/>
      <Parameter name="Motion" type="string" value="Table"/>
      <Parameter name="Table File" type="string" value="no_such_motion.txt"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
