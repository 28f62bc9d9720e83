<!-- A current stopped by a wall: the reflected bore and the force it leaves
     on the wall (3D). A channel 0.1 m wide with a flat bed holds water
     h1 = 0.05 m deep flowing at u1 = 0.3 m/s (Froude number 0.43), fed by
     the inflow boundary at x = 0.1 m (eta = 0, u = u1: current.txt); at
     x = 1.1 m a building spans the channel (wall.geojson). At t = 0 the flow
     meets the wall; a bore of depth h2 runs back upstream at speed w and
     leaves the water between it and the wall at rest, h2 deep. Shallow-water
     theory (mass and momentum across the bore) gives h2 = 0.0734 m,
     w = 0.642 m/s and the force on the wall rho g h2^2 W / 2 = 2.64 N, 2.15
     times the still-water force of h1 (verification/cases/bore_on_a_wall).
     The bore reaches the inflow plane after 1.56 s.
       mpirun -np 2 build/drivers/nami inputs/tsunami/bore_on_a_wall_3d.xml -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <Parameter name="Initial Velocity" type="string" value="Uniform"/>
    <Parameter name="Uniform Velocity" type="Array(double)" value="{0.3, 0, 0}"/>
    <ParameterList name="Terrain">
      <Parameter name="File" type="string" value="inputs/tsunami/bore_on_a_wall/bed.asc"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Side Walls" type="bool" value="true"/>
      <Parameter name="Wall Top" type="double" value="0.1"/>
      <ParameterList name="Buildings">
        <Parameter name="File" type="string" value="inputs/tsunami/bore_on_a_wall/wall.geojson"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="Inflow">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Position" type="double" value="0.1"/>
      <Parameter name="Side" type="int" value="1"/>
      <Parameter name="Bed Elevation" type="double" value="-0.05"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Series File" type="string" value="inputs/tsunami/bore_on_a_wall/current.txt"/>
      <Parameter name="Lateral Range" type="Array(double)" value="{0, 0.1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="1.4"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{1.25, 0.15, 0.15}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.05"/>
    <Parameter name="Sample Interval" type="double" value="0.01"/>
    <ParameterList name="Tsunami Gauges">
      <Parameter name="Names" type="Array(string)" value="{upstream, middle, wall}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.35, 0.05, 0.6, 0.05, 1.08, 0.05}"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Bottom" type="double" value="-0.05"/>
      <Parameter name="Top" type="double" value="0.1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/bore_on_a_wall_3d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.1"/>
  </ParameterList>
</ParameterList>
