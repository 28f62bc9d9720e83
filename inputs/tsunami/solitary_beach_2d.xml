<!-- NTHMP benchmark 4 (2D): a solitary wave of height H on still water of
     depth d = 0.15 m runs up the 1:19.85 beach of the Caltech tank
     (Synolakis 1987; verification/data/nthmp_bp07/README.md gives the
     sources). Axes as the benchmark: x seaward, x = 0 the still-water
     shoreline, z up with the still-water level z = 0; the bed is
     z = -x/19.85 from the land behind the shore (x = -1.5) down to
     X0 = 19.85 d = 2.9775 m, flat at -d beyond, to a wall at x = 5.4.
     The wave starts centred at X1 = X0 + L, L = d arccosh(sqrt 20) / gamma,
     gamma = sqrt(3H / 4d) (the benchmark's rule), travelling towards -x.
     Scene/Solitary Wave/Height and Depth set H and d: the default
     H/d = 0.3 is the breaking case (H = 0.045 m: X1 = 3.66633 m); for
     another H, set Crest Position to X0 + L of that H. Snapshots every
     5 tau (tau = sqrt(d/g) = 0.123655 s) to 35 tau give the laboratory
     profiles' times 15, 20, 25, 30 tau; runup.csv the run-up.
       mpirun -np 2 build/drivers/nami inputs/tsunami/solitary_beach_2d.xml -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.01"/>
    <ParameterList name="Terrain">
      <Parameter name="Profile" type="string" value="Deck"/>
      <Parameter name="Profile X" type="Array(double)" value="{-1.5, 2.9775, 5.4}"/>
      <Parameter name="Profile Z" type="Array(double)" value="{0.0755668, -0.15, -0.15}"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Side Walls" type="bool" value="true"/>
      <Parameter name="Wall Top" type="double" value="0.2"/>
    </ParameterList>
    <ParameterList name="Solitary Wave">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Height" type="double" value="0.045"/>
      <Parameter name="Depth" type="double" value="0.15"/>
      <Parameter name="Crest Position" type="double" value="3.66633"/>
      <Parameter name="Direction" type="int" value="-1"/>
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
    <Parameter name="End Time" type="double" value="4.32792"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-1.6, -0.25}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{5.5, 0.4}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.15"/>
    <Parameter name="Sample Interval" type="double" value="0.01"/>
    <ParameterList name="Tsunami Gauges">
      <Parameter name="Names" type="Array(string)" value="{x_0.25d, x_2d, x_5d, x_10d, x_20d}"/>
      <Parameter name="Positions" type="Array(double)" value="{0.0375, 0.3, 0.75, 1.5, 3.0}"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Bottom" type="double" value="-0.2"/>
      <Parameter name="Top" type="double" value="0.2"/>
    </ParameterList>
    <ParameterList name="Run-up">
      <Parameter name="Enabled" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/solitary_beach_2d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.618274"/>
  </ParameterList>
</ParameterList>
