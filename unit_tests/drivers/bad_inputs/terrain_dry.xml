<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.05"/>
    <ParameterList name="Terrain">
      <Parameter name="Profile X" type="Array(double)" value="{0, 1}"/>
      <Parameter name="Profile Z" type="Array(double)" value="{0.1, 0.3}"/>
      <Parameter name="Still Water Level" type="double" value="0.05"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
