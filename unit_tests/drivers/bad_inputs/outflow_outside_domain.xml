<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Boundaries">
    <ParameterList name="Outflow">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Axis" type="int" value="0"/>
      <Parameter name="Position" type="double" value="1.5"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
