<ParameterList name="Nami Deck">
  <Parameter name="Dimension" type="int" value="2"/>
</ParameterList>
