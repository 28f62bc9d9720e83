<!-- A block of fluid particles on a lattice: the foundation's smoke test.
     Prints the decomposition, neighbour statistics and summation density.
       mpirun -np 2 build/drivers/nami inputs/particle_block.xml -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Block"/>
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <Parameter name="Reference Density" type="double" value="1000"/>
    <ParameterList name="Block">
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1, 1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Kernel">
    <Parameter name="Type" type="string" value="Wendland C2"/>
    <Parameter name="Smoothing Length Ratio" type="double" value="1.5"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{1.1, 1.1}"/>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="None"/>
  </ParameterList>
  <ParameterList name="Partition">
    <Parameter name="Method" type="string" value="METIS"/>
  </ParameterList>
</ParameterList>
