<!-- A tsunami bore into a coastal town (3D, laboratory scale): Nami's picture
     of what it does. A basin 3.2 m x 1.2 m: 0.2 m of still water offshore, a
     1:8 beach from x = 0.6 m to the shoreline at x = 2.2 m, a 1:20 coastal
     plain beyond,
     and on it a town of twelve houses in a 3 x 4 block grid (one with a
     courtyard, one with an annex). The bed is an ESRI ASCII raster and the
     houses GeoJSON footprints, both in projected coordinates (eastings and
     northings of a made-up coast; Offset makes them local), written by
     inputs/tsunami/coastal_town/make_coastal_town.py (README.md there).
     The inflow boundary at x = 0.1 m raises the surface by 0.05 m over
     0.4 s, holds it to t = 1.2 s and lowers it back by t = 2 s (bore.txt):
     the long wave steepens into a bore on the beach and floods the town. Out: inundation maps (maximum depth, speed, momentum flux,
     arrival time, inundated mask) as HDF5 + XDMF, ESRI ASCII grids and
     max_depth.png; forces on every house (building_forces.csv); tsunami
     gauges offshore, on the beach, at the shore and in a street; run-up
     along two transects.
     dx = 0.02 m: about 130,000 particles, some minutes on 2 cores;
     Scene/Particle Spacing scales it (0.01: about 1e6 particles).
       mpirun -np 2 build/drivers/nami inputs/tsunami/coastal_town_3d.xml -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.02"/>
    <ParameterList name="Terrain">
      <Parameter name="File" type="string" value="inputs/tsunami/coastal_town/bed.asc"/>
      <Parameter name="Offset" type="Array(double)" value="{512000, 3712000, 0}"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Side Walls" type="bool" value="true"/>
      <Parameter name="Wall Top" type="double" value="0.3"/>
      <ParameterList name="Buildings">
        <Parameter name="File" type="string" value="inputs/tsunami/coastal_town/buildings.geojson"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="Inflow">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Position" type="double" value="0.1"/>
      <Parameter name="Side" type="int" value="1"/>
      <Parameter name="Bed Elevation" type="double" value="-0.2"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Series File" type="string" value="inputs/tsunami/coastal_town/bore.txt"/>
      <Parameter name="Lateral Range" type="Array(double)" value="{0, 1.2}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="4"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1, -0.35}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{3.3, 1.3, 0.45}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.2"/>
    <Parameter name="Sample Interval" type="double" value="0.02"/>
    <ParameterList name="Tsunami Gauges">
      <Parameter name="Names" type="Array(string)" value="{offshore, beach, shore, street}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.4, 0.6, 1.6, 0.6, 2.2, 0.6, 2.52, 0.4}"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Bottom" type="double" value="-0.3"/>
      <Parameter name="Top" type="double" value="0.4"/>
    </ParameterList>
    <ParameterList name="Run-up">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Transect Names" type="Array(string)" value="{open, street}"/>
      <Parameter name="Transect Points" type="Array(double)" value="{1.4, 0.12, 3.2, 0.12, 1.4, 0.4, 3.2, 0.4}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/coastal_town_3d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.25"/>
    <Parameter name="Snapshot Precision" type="string" value="Single"/>
    <ParameterList name="Inundation Maps">
      <Parameter name="Cell Size" type="double" value="0.04"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
