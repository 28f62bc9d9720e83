<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scheme"><Parameter name="Name" type="string" value="ISPH"/><ParameterList name="Linear Solver"><Parameter name="Type" type="string" value="Jacobi Magic"/></ParameterList></ParameterList>
</ParameterList>
