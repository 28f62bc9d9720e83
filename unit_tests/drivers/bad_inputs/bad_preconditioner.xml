<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scheme"><Parameter name="Name" type="string" value="ISPH"/><ParameterList name="Preconditioner"><Parameter name="Type" type="string" value="AMG Magic"/></ParameterList></ParameterList>
</ParameterList>
