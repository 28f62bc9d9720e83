<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scheme"><Parameter name="Name" type="string" value="SPHysics"/></ParameterList>
</ParameterList>
