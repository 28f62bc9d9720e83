<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    
  </ParameterList>
  <ParameterList name="Domain"><Parameter name="Lower Corner" type="Array(double)" value="{1, 1}"/><Parameter name="Upper Corner" type="Array(double)" value="{0, 2}"/></ParameterList>
</ParameterList>
