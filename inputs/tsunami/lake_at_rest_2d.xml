<!-- Lake at rest (2D) on the beach of NTHMP benchmark 4 (Synolakis 1987; the
     Caltech tank, verification/data/nthmp_bp07/README.md gives the sources):
     still water of depth d = 0.15 m over a 1:19.85 beach. Axes as the
     benchmark: x seaward, x = 0 the still-water shoreline, z up with the
     still-water level z = 0; the bed is z = -x/19.85 from the land behind the
     shore (x = -0.5) down to X0 = 19.85 d = 2.97750 m, flat at -d beyond, to
     the tank's far end at x = 4.0 (the benchmark's tank is 31.73 m long: a
     shorter flat part suffices at rest). Vertical walls close both ends
     (Terrain/Side Walls) up to z = 0.1. At rest the water must stay so:
     after 5 s RMS speed < 1 % and max speed < 5 % of sqrt(g d), pressure
     within 2 % (L2) of rho g (0 - z), no particle below the bed.
       mpirun -np 2 build/drivers/nami inputs/tsunami/lake_at_rest_2d.xml -->
<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="2"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.01"/>
    <ParameterList name="Terrain">
      <Parameter name="Profile" type="string" value="Deck"/>
      <Parameter name="Profile X" type="Array(double)" value="{-0.5, 2.9775, 4.0}"/>
      <Parameter name="Profile Z" type="Array(double)" value="{0.0251889, -0.15, -0.15}"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Side Walls" type="bool" value="true"/>
      <Parameter name="Wall Top" type="double" value="0.1"/>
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
    <Parameter name="End Time" type="double" value="5.0"/>
  </ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.6, -0.25}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{4.1, 0.3}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.15"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="runs/lake_at_rest_2d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.5"/>
  </ParameterList>
</ParameterList>
