<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Partition"><Parameter name="Method" type="string" value="ParMETIS"/></ParameterList>
</ParameterList>
