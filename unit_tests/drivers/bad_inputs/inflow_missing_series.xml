<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Boundaries">
    <ParameterList name="Inflow">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Position" type="double" value="0.2"/>
      <Parameter name="Series File" type="string" value="no_such_series.txt"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
