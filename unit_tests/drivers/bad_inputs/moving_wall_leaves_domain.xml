<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Boundaries">
    <ParameterList name="Moving Wall">
      <Parameter name="Enabled" type="bool" value="true"/>
      <!-- the tank's left wall, pushed by a paddle whose stroke (1.15 m) runs it past the domain's right end -->
      <Parameter name="Region Lower Corner" type="Array(double)" value="{-0.1, 0}"/>
      <Parameter name="Region Upper Corner" type="Array(double)" value="{0, 1}"/>
      <Parameter name="Motion" type="string" value="Solitary Wave Paddle"/>
      <Parameter name="Wave Height" type="double" value="0.5"/>
      <Parameter name="Water Depth" type="double" value="0.5"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
