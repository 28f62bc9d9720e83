<ParameterList name="Nami"><Parameter name="Dimension" type="int" value="2"/>
