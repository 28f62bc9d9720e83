<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <ParameterList name="Solitary Wave">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Height" type="double" value="0.05"/>
      <Parameter name="Depth" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
