<!-- The scale benchmark: the SPHERIC test 2 tank (inputs/dam_break_3d.xml,
     without its probes) at a spacing that fills this machine, EISPH, a few
     steps, no output but the run log and summary.json. Its size is set by
     Scene/Particle Spacing alone:
       0.0102    about 1.0e6 particles      0.002993  about 2.95e7
       0.0025115 about 4.89e7               0.00248   about 5.07e7
     At 5e7 particles on 2 ranks it needs about 18 GB (measured peaks in
     doc/performance.md); the run refuses to start where the memory
     estimate does not fit the node. The decomposition is the default
     bisection, computed on all ranks together with nothing sized by the
     grid; METIS would partition the whole cell graph on rank 0, which at
     this size costs minutes and gigabytes there.
       mpirun -np 2 build/drivers/nami inputs/scale_3d.xml
     (another size: the driver's set option, Scene/Particle Spacing=0.0102) -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.00248"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{3.22, 1.0, 1.0}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{1.992, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3.22, 1.0, 0.55}"/>
    </ParameterList>
    <ParameterList name="Obstacle">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0.6635, 0.2985, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.8245, 0.7015, 0.161}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="2.0"/>
    <Parameter name="Maximum Steps" type="int" value="5"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.2, -0.2, -0.2}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{3.42, 1.2, 1.6}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.55"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/scale_3d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.0"/>
  </ParameterList>
</ParameterList>
