<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Boundaries">
    <ParameterList name="Moving Wall">
      <Parameter name="Enabled" type="bool" value="true"/>
      <!-- inside the water: no wall or dummy particle -->
      <Parameter name="Region Lower Corner" type="Array(double)" value="{0.2, 0.2}"/>
      <Parameter name="Region Upper Corner" type="Array(double)" value="{0.4, 0.4}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
