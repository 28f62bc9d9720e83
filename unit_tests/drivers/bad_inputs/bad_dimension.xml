<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="4"/>
  <ParameterList name="Scene">
    
  </ParameterList>
  
</ParameterList>
