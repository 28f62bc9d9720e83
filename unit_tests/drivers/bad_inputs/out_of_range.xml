<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Particle Spacing" type="double" value="-0.01"/>
  </ParameterList>
  
</ParameterList>
