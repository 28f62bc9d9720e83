<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    
  </ParameterList>
  <ParameterList name="Kernel"><Parameter name="Type" type="string" value="Gaussian"/></ParameterList>
</ParameterList>
