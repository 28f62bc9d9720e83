<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Particle Spacing" type="string" value="fine"/>
  </ParameterList>
  
</ParameterList>
