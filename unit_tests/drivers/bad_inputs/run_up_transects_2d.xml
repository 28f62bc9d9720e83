<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Probes">
    <ParameterList name="Run-up">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Transect Names" type="Array(string)" value="{t}"/>
      <Parameter name="Transect Points" type="Array(double)" value="{0, 0, 1, 0}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
