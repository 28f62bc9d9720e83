<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Output"><Parameter name="Snapshot Fields" type="Array(string)" value="{velocity, vorticity}"/></ParameterList>
</ParameterList>
