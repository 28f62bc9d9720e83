<!-- Lake at rest (3D) over the Monai valley bathymetry of NTHMP benchmark 7
     (1:400 laboratory model; verification/data/nthmp_bp07/README.md): a
     0.4 m x 0.4 m crop of the basin, x in [1.6, 2.0], y in [1.5, 1.9]
     (raster coordinates), where still water is 0.075-0.085 m deep, closed by
     vertical walls. Offset puts the crop's lower corner at the local origin;
     z up, the still-water level z = 0 (the file stores depth positive down).
     dx = 0.01 m (8 particles deep, 23,750 particles) runs in about ten
     minutes on 2 cores; the shallow shore (x > 3.5, depths of 1-3 cm) needs
     a few millimetres. At rest the water must stay
     so: after 2 s RMS speed < 1 % and max speed < 5 % of sqrt(g d_max),
     pressure within 2 % (L2) of rho g (0 - z), no particle below the bed.
       mpirun -np 2 build/drivers/nami inputs/tsunami/lake_at_rest_3d.xml -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.01"/>
    <ParameterList name="Terrain">
      <Parameter name="File" type="string" value="verification/data/nthmp_bp07/Benchmark_2_Bathymetry.txt"/>
      <Parameter name="Format" type="string" value="XYZ"/>
      <Parameter name="Depth Positive Down" type="bool" value="true"/>
      <Parameter name="Crop Lower" type="Array(double)" value="{1.6, 1.5}"/>
      <Parameter name="Crop Upper" type="Array(double)" value="{2.0, 1.9}"/>
      <Parameter name="Offset" type="Array(double)" value="{1.6, 1.5, 0}"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Side Walls" type="bool" value="true"/>
      <Parameter name="Wall Top" type="double" value="0.03"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <!-- Fickian shifting, interior particles only (doc/theory.md, section 2):
         without it the still water is not still (verification/findings.md,
         "Lake at rest on terrain"). -->
    <Parameter name="Particle Shifting" type="string" value="Fickian"/>
  </ParameterList>
  <ParameterList name="Scheme">
    <Parameter name="Name" type="string" value="EISPH"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="2.0"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05, -0.15}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.45, 0.45, 0.1}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.08"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/lake_at_rest_3d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.5"/>
  </ParameterList>
</ParameterList>
