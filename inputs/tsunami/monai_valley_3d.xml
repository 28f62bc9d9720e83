<!-- NTHMP benchmark 7: the 1:400 laboratory model of the Monai valley
     (Okushiri tsunami, 1993; Matsuyama & Tanaka 2001;
     verification/data/nthmp_bp07/README.md). The basin is the benchmark's
     5.488 m x 3.402 m bathymetry (XYZ, depth positive down), still water at
     z = 0, 13.5 cm deep at x = 0. The incident wave of
     Benchmark_2_input.txt (a leading depression, then a 16 mm crest at
     t = 12.25 s) comes in through the inflow boundary whose buffer starts at
     x = 0 (its plane at x = 3 dx); the walls at y = 0, y = 3.402 m and
     x = 5.488 m reflect, as the benchmark asks. Tsunami gauges 5, 7 and 9
     (x = 4.521 m; y = 1.196, 1.696, 2.196 m) against output_ch5-7-9.csv;
     run-up along the gully (y = 1.85 m), where the laboratory's highest
     run-up was; inundation maps over the whole basin.
     dx = 0.01 m puts 1.6 particles across the crest: about 1.05 million
     fluid and 2.1 million particles in all, far more than this 2-core
     machine runs for 25 s; Scene/Particle Spacing = 0.005, 0.004, 0.003
     (8, 16, 39 million fluid particles) are the cluster runs
     (doc/performance.md gives their cost). The full verification suite runs
     Scene/Particle Spacing = 0.025 with Cell Size 0.05 (176,808 particles,
     66,338 fluid; verification/cases/monai_valley), what this machine runs
     in under an hour.
       mpirun -np 2 build/drivers/nami inputs/tsunami/monai_valley_3d.xml  (with the dry-run option first) -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.01"/>
    <ParameterList name="Terrain">
      <Parameter name="File" type="string" value="verification/data/nthmp_bp07/Benchmark_2_Bathymetry.txt"/>
      <Parameter name="Format" type="string" value="XYZ"/>
      <Parameter name="Depth Positive Down" type="bool" value="true"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Side Walls" type="bool" value="true"/>
      <Parameter name="Wall Top" type="double" value="0.15"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="Inflow">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Position" type="double" value="0.03"/>
      <Parameter name="Side" type="int" value="1"/>
      <Parameter name="Buffer Layers" type="int" value="3"/>
      <Parameter name="Bed Elevation" type="double" value="-0.13535"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Series File" type="string" value="verification/data/nthmp_bp07/Benchmark_2_input.txt"/>
      <Parameter name="Lateral Range" type="Array(double)" value="{0, 3.402}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="25"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1, -0.25}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{5.6, 3.5, 0.3}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.135"/>
    <Parameter name="Sample Interval" type="double" value="0.05"/>
    <ParameterList name="Tsunami Gauges">
      <Parameter name="Names" type="Array(string)" value="{ch5, ch7, ch9}"/>
      <Parameter name="Positions" type="Array(double)" value="{4.521, 1.196, 4.521, 1.696, 4.521, 2.196}"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Bottom" type="double" value="-0.2"/>
      <Parameter name="Top" type="double" value="0.2"/>
    </ParameterList>
    <ParameterList name="Run-up">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Transect Names" type="Array(string)" value="{gully}"/>
      <Parameter name="Transect Points" type="Array(double)" value="{4.6, 1.85, 5.45, 1.85}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/monai_valley_3d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.5"/>
    <Parameter name="Snapshot Precision" type="string" value="Single"/>
    <Parameter name="Checkpoint Interval" type="int" value="2000"/>
    <ParameterList name="Inundation Maps">
      <Parameter name="Cell Size" type="double" value="0.02"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
