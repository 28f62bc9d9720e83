<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.05"/>
    <ParameterList name="Terrain">
      <Parameter name="File" type="string" value="no_such_bathymetry.asc"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
