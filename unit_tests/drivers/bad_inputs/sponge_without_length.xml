<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Boundaries">
    <ParameterList name="Sponge">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Start" type="double" value="0.8"/>
      <Parameter name="End" type="double" value="0.8"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
