<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Output">
    <ParameterList name="Inundation Maps">
      <Parameter name="Cell Size" type="double" value="0.005"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
