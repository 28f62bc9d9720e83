<!-- A steady current through a flat channel between two open boundaries,
     the depth-drift check of the inflow boundary:
       mpirun -np 2 build/drivers/nami inputs/tsunami/inflow_channel_2d.xml
     Still water d = 0.1 m deep flows at U = 0.1 m/s (Froude number 0.1)
     from the Inflow plane at x = 0 to the Open Outlet plane at x = 2 m.
     Both hold eta = 0 and u = U (inflow_channel_current.txt); the fluid
     starts with u = U everywhere. Water enters through the inflow buffer
     behind x = 0, leaves through the outlet buffer beyond x = 2 m, and the
     depth between them should stay d: tsunami gauges G1-G3 at 0.5, 1 and
     1.5 m read it (verification/acceptance, inflow channel). The end walls
     stand behind the buffers and see no water. -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <Parameter name="Initial Velocity" type="string" value="Uniform"/>
    <Parameter name="Uniform Velocity" type="Array(double)" value="{0.1, 0}"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{-0.1, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{2.1, 0.2}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{2, 0.1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="Inflow">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Position" type="double" value="0"/>
      <Parameter name="Side" type="int" value="1"/>
      <Parameter name="Bed Elevation" type="double" value="0"/>
      <Parameter name="Still Water Level" type="double" value="0.1"/>
      <Parameter name="Series File" type="string" value="inputs/tsunami/inflow_channel_current.txt"/>
    </ParameterList>
    <ParameterList name="Open Outlet">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Position" type="double" value="2"/>
      <Parameter name="Side" type="int" value="-1"/>
      <Parameter name="Bed Elevation" type="double" value="0"/>
      <Parameter name="Still Water Level" type="double" value="0.1"/>
      <Parameter name="Series File" type="string" value="inputs/tsunami/inflow_channel_current.txt"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="20"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.2, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{2.2, 0.3}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Sample Interval" type="double" value="0.05"/>
    <ParameterList name="Tsunami Gauges">
      <Parameter name="Names" type="Array(string)" value="{G1, G2, G3}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.5, 1.0, 1.5}"/>
      <Parameter name="Still Water Level" type="double" value="0.1"/>
      <Parameter name="Top" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/inflow_channel_2d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.5"/>
    <Parameter name="Progress Interval" type="int" value="1000"/>
  </ParameterList>
</ParameterList>
