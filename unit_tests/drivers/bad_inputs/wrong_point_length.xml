<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    
  </ParameterList>
  <ParameterList name="Domain"><Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/></ParameterList>
</ParameterList>
