<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value="-1"/></ParameterList>
</ParameterList>
