# Driver-level tests: the real input schema, through the real executable.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_input_error.sh)
set(decks ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)

string(REPLACE ";" " " mpiexec_flags "${NAMI_MPIEXEC_FLAGS}")

function(nami_add_input_error_test name)
  add_test(NAME driver_input_error_${name}
    COMMAND ${expect} $<TARGET_FILE:nami> ${decks}/${name}.xml ${scratch}/${name} ${ARGN})
  set_tests_properties(driver_input_error_${name} PROPERTIES LABELS "driver")
endfunction()

# The same at 1, 2 and 3 ranks: every rank finds the error, rank 0 prints it once.
function(nami_add_parallel_input_error_test name deck)
  foreach(np 1 2 3)
    set(test driver_input_error_${name}_np${np})
    add_test(NAME ${test} COMMAND ${expect} $<TARGET_FILE:nami> ${deck} ${scratch}/${name}_np${np} ${ARGN})
    set_tests_properties(${test} PROPERTIES LABELS "driver" PROCESSORS ${np})
    if(np GREATER 1)
      set_tests_properties(${test} PROPERTIES
        ENVIRONMENT "NAMI_LAUNCH=${MPIEXEC_EXECUTABLE} -np ${np} ${mpiexec_flags}")
    endif()
  endforeach()
endfunction()

nami_add_input_error_test(unknown_name "unknown parameter 'Nami/Scene/Partcle Spacing'" "Particle Spacing")
nami_add_input_error_test(wrong_type "Nami/Scene/Particle Spacing" "double" "string")
nami_add_input_error_test(bad_enum "Nami/Kernel/Type" "Gaussian" "Wendland C2" "Cubic Spline" "Quintic Spline")
nami_add_input_error_test(out_of_range "Nami/Scene/Particle Spacing" "-0.01")
nami_add_input_error_test(wrong_point_length "Nami/Domain/Lower Corner" "2")
nami_add_input_error_test(bad_dimension "Nami/Dimension" "4" "accepted: 2, 3")
nami_add_input_error_test(inverted_domain "Nami/Domain" "Upper Corner" "Lower Corner")
nami_add_input_error_test(malformed_xml "malformed_xml.xml")

# The documented defaults are themselves a valid input that runs.
foreach(dim 2 3)
  add_test(NAME driver_print_defaults_runs_${dim}d
    COMMAND bash -c "set -eo pipefail; '$<TARGET_FILE:nami>' --print-defaults ${dim} > defaults_${dim}d.xml; \
${MPIEXEC_EXECUTABLE} -np 2 ${mpiexec_flags} '$<TARGET_FILE:nami>' defaults_${dim}d.xml --set 'Time/End Time=0.005' --set 'Output/Directory=defaults_${dim}d' | tee run_${dim}d.log; \
grep -q 'Nami run summary: EISPH, ${dim}D, 2 rank' run_${dim}d.log"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(driver_print_defaults_runs_${dim}d PROPERTIES LABELS "driver" PROCESSORS 2)
endforeach()

# One bad deck per input section of the time-stepping run.
nami_add_input_error_test(bad_scheme "Nami/Scheme/Name" "SPHysics" "EISPH" "ISPH" "WCSPH")
nami_add_input_error_test(negative_end_time "Nami/Time/End Time" "-1")
nami_add_input_error_test(sensor_positions_length "Nami/Probes/Pressure Sensors/Positions" "3 numbers" "4")
nami_add_input_error_test(bad_snapshot_field "Nami/Output/Snapshot Fields" "vorticity" "velocity")
nami_add_input_error_test(bad_belos_solver "Nami/Scheme/Linear Solver/Type" "Jacobi Magic" "GMRES")
nami_add_input_error_test(bad_preconditioner "Nami/Scheme/Preconditioner/Type" "AMG Magic" "MueLu" "CHEBYSHEV")
nami_add_input_error_test(bad_partition "Nami/Partition/Method" "ParMETIS" "METIS" "RCB")
nami_add_input_error_test(bad_boundary_weight "Nami/Partition/Boundary Weight" "0" "0\\.01")
nami_add_input_error_test(bad_turbulence "Nami/Physics/Turbulence Model" "k-epsilon" "Smagorinsky" "Nami/Physics/Smagorinsky Constant")
nami_add_input_error_test(bad_shifting "'Xu' for 'Nami/Physics/Particle Shifting'" "'None', 'Fickian'"
  "20 for 'Nami/Physics/Shifting Coefficient'" "\\[0\\.1, 10\\]" "'Mean' for 'Nami/Physics/Shifting Speed'"
  "'Fastest', 'Particle'")

# A run that blows up stops with its report, a final snapshot and summary.json.
add_test(NAME driver_blow_up_reported
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_blow_up.sh $<TARGET_FILE:nami> ${PROJECT_SOURCE_DIR}/inputs/dam_break_2d.xml
          ${scratch}/blow_up ${MPIEXEC_EXECUTABLE} ${NAMI_MPIEXEC_FLAGS})
set_tests_properties(driver_blow_up_reported PROPERTIES LABELS "driver" PROCESSORS 2)

# The scene options for verification and stability studies.
nami_add_input_error_test(bad_scene_type "Nami/Scene/Type" "Ellipse" "'Block', 'Tank', 'Drop'")
nami_add_input_error_test(drop_radius_below_spacing "Nami/Scene/Drop/Radius" "below one Particle Spacing")
nami_add_input_error_test(exact_pressure_without_drop "Nami/Scene/Initial Pressure" "'Exact'" "'Drop' only")
nami_add_input_error_test(perturbation_amplitude "Nami/Scene/Perturbation/Amplitude" "0\\.7" "\\[0, 0\\.5\\]")
nami_add_input_error_test(extra_positions_length "Nami/Scene/Extra Fluid Particles/Positions" "given 3 values"
  "a multiple of 2 numbers")
nami_add_input_error_test(extra_velocities_length "Nami/Scene/Extra Fluid Particles/Velocities" "has 4 numbers"
  "none \\(at rest\\) or 2")
nami_add_input_error_test(extra_outside_domain "Nami/Scene/Extra Fluid Particles/Positions" "particle 1"
  "outside the Domain" "Nami/Domain")
nami_add_input_error_test(extra_overlaps_wall "Nami/Scene/Extra Fluid Particles/Positions" "particle 0"
  "overlaps the wall particles")

# Periodic axes: what the neighbour search needs and what a scene must fit.
nami_add_input_error_test(periodic_too_short "Nami/Domain/Periodic Axes" "axis X" "3 search radii")
nami_add_input_error_test(periodic_axes_2d "Nami/Domain/Periodic Axes" "XZ" "None" "XY")
nami_add_input_error_test(periodic_tank "Nami/Domain/Periodic Axes" "Tank" "cannot be periodic" "Block")
nami_add_input_error_test(periodic_block_outside "Nami/Domain/Periodic Axes" "axis X" "must lie inside")
nami_add_input_error_test(periodic_lattice_open "Nami/Domain/Periodic Axes" "gap of 0.01" "whole" "Particle Spacing")
nami_add_input_error_test(periodic_clamp "Nami/Scheme/Clamp Negative Pressure" "zero mean" "false")
nami_add_input_error_test(taylor_green_not_square "Nami/Scene/Initial Velocity" "square" "1 by 0.5")

# A periodic Taylor-Green run at 1, 2 and 3 ranks, and restarted on another
# rank count: EISPH to the bit; ISPH within 1e-7 of each field's largest
# magnitude (the Krylov reductions; measured 1e-8 after 40 steps with the
# deck's particle shifting, 2e-10 without).
find_program(NAMI_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
foreach(scheme EISPH ISPH)
  if(scheme STREQUAL "EISPH")
    set(tolerance 0)
  else()
    set(tolerance 1e-7)
  endif()
  add_test(NAME driver_taylor_green_ranks_${scheme}
    COMMAND ${NAMI_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/taylor_green_ranks.py $<TARGET_FILE:nami>
            ${PROJECT_SOURCE_DIR}/verification/cases/taylor_green/deck.xml ${scratch}/taylor_green_${scheme}
            ${scheme} ${tolerance} ${MPIEXEC_EXECUTABLE} ${NAMI_MPIEXEC_FLAGS})
  set_tests_properties(driver_taylor_green_ranks_${scheme} PROPERTIES LABELS "driver" PROCESSORS 3 TIMEOUT 600)
endforeach()

# Probes, obstacles and the deck itself: refused before anything runs
# (without these checks, sensors and gauges recorded zeros and the column
# overlapping the obstacle blew up at its first step).
nami_add_parallel_input_error_test(sensor_outside_domain ${decks}/sensor_outside_domain.xml
  "'Nami/Probes/Pressure Sensors/Positions'" "sensor 1 \\('s1'\\) at \\{1.2, 0.1\\}" "outside the Domain"
  "accepted: points inside 'Nami/Domain'")
nami_add_parallel_input_error_test(sensor_inside_wall ${decks}/sensor_inside_wall.xml
  "'Nami/Probes/Pressure Sensors/Positions'" "sensor 1 \\('s1'\\)" "inside the wall of the tank 'Nami/Scene/Tank'"
  "accepted: .*at most half a Particle Spacing into a wall")
nami_add_parallel_input_error_test(sensor_normal_into_wall ${decks}/sensor_normal_into_wall.xml
  "'Nami/Probes/Pressure Sensors/Normals'" "sensor 1 \\('s1'\\) reads the fluid at \\{1.025, 0.2\\}"
  "inside the wall" "accepted: normals pointing into the fluid")
nami_add_parallel_input_error_test(sensor_inside_obstacle ${decks}/sensor_inside_obstacle.xml
  "'Nami/Probes/Pressure Sensors/Positions'" "sensor 1 \\('s1'\\)" "inside the obstacle 'Nami/Scene/Obstacle'"
  "accepted:")
nami_add_parallel_input_error_test(gauge_outside_domain ${decks}/gauge_outside_domain.xml
  "'Nami/Probes/Water Level Gauges/Positions'" "gauge 1 \\('g1'\\) at \\{1.3\\}" "outside the Domain"
  "accepted: horizontal positions inside 'Nami/Domain'")
nami_add_parallel_input_error_test(gauge_in_wall ${decks}/gauge_in_wall.xml
  "'Nami/Probes/Water Level Gauges/Positions'" "gauge 1 \\('g1'\\)" "outside the inner box of the tank"
  "accepted: positions over the tank's floor")
nami_add_parallel_input_error_test(gauge_inside_obstacle ${decks}/gauge_inside_obstacle.xml
  "'Nami/Probes/Water Level Gauges/Positions'" "gauge 1 \\('g1'\\)" "inside the obstacle 'Nami/Scene/Obstacle'"
  "accepted: lines that reach the fluid")
nami_add_parallel_input_error_test(column_overlaps_obstacle ${decks}/column_overlaps_obstacle.xml
  "'Nami/Scene/Water Column' \\{0, 0\\} - \\{0.5, 0.5\\} overlaps 'Nami/Scene/Obstacle'"
  "accepted: a water column clear of the obstacle")
nami_add_parallel_input_error_test(outflow_outside_domain ${decks}/outflow_outside_domain.xml
  "'Nami/Boundaries/Outflow/Position' = 1.5" "outside the domain box" "accepted: a position inside it")
nami_add_parallel_input_error_test(sponge_without_length ${decks}/sponge_without_length.xml
  "'Nami/Boundaries/Sponge/Start' and 'End' are both 0.8" "accepted: End != Start")
nami_add_parallel_input_error_test(solitary_wave_depth ${decks}/solitary_wave_depth.xml
  "'Nami/Scene/Solitary Wave/Depth' = 0.3 is not the still-water depth of the tank, 0.5"
  "accepted: that depth within half a Particle Spacing")
nami_add_parallel_input_error_test(run_up_transects_2d ${decks}/run_up_transects_2d.xml
  "'Nami/Probes/Run-up/Transect Names' and 'Transect Points' are for 3D runs" "accepted: empty")
nami_add_parallel_input_error_test(root_not_nami ${decks}/root_not_nami.xml
  "the root ParameterList is named 'Nami Deck'" "accepted: 'Nami'")
nami_add_parallel_input_error_test(deck_is_directory ${decks}
  "input file '.*bad_inputs': is a directory" "accepted: an XML file")

# Faults on several ranks (fault_cases.py): every failure ends the whole job
# promptly, its message printed once, with what was written left usable.
# The heavier cases run at 2 ranks only.
set(cases_at_3_ranks output_under_file csv_full_at_start snapshot_full checkpoint_full memory_too_large
    restart_other_deck one_rank_fails)
foreach(case ${cases_at_3_ranks} output_not_writable output_uncreatable csv_full_mid_run memory_limit dry_run
             dry_run_too_large memory_estimate_tracks_run restart_other_spacing_kernel restart_unreadable)
  set(ranks 2)
  if(case IN_LIST cases_at_3_ranks)
    list(APPEND ranks 3)
  endif()
  foreach(np IN LISTS ranks)
    add_test(NAME driver_fault_${case}_np${np}
      COMMAND ${NAMI_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fault_cases.py ${case} ${np} $<TARGET_FILE:nami>
              ${PROJECT_SOURCE_DIR}/inputs/dam_break_2d.xml ${scratch}/fault_${case}_np${np}
              ${MPIEXEC_EXECUTABLE} ${NAMI_MPIEXEC_FLAGS})
    # 77: a case that cannot be made here (no permission denied to root) is skipped, not passed.
    set_tests_properties(driver_fault_${case}_np${np} PROPERTIES LABELS "driver" PROCESSORS ${np} TIMEOUT 600
                         SKIP_RETURN_CODE 77)
  endforeach()
endforeach()

# Terrain scenes: a raster that cannot be used, or a bed that holds no water,
# refused on every rank before anything is built. The decks naming a raster
# beside them are configured with its absolute path.
set(NAMI_BAD_INPUTS ${decks})
foreach(deck terrain_malformed terrain_nodata terrain_crop_outside)
  configure_file(${decks}/${deck}.xml.in ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs/${deck}.xml @ONLY)
endforeach()
set(configured ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs)
nami_add_parallel_input_error_test(terrain_missing_file ${decks}/terrain_missing_file.xml
  "'Nami/Scene/Terrain/File' = 'no_such_bathymetry.asc'" "cannot open")
nami_add_parallel_input_error_test(terrain_malformed ${configured}/terrain_malformed.xml
  "'Nami/Scene/Terrain/File' = '.*terrain_malformed.asc'" "line 9: '-0.1b' is not a number" "accepted: an ESRI ASCII")
nami_add_parallel_input_error_test(terrain_nodata ${configured}/terrain_nodata.xml
  "'Nami/Scene/Terrain/File' = '.*terrain_nodata.asc'" "NODATA at the node \\(0.35, 0.25\\)" "accepted: a crop")
nami_add_parallel_input_error_test(terrain_crop_outside ${configured}/terrain_crop_outside.xml
  "'Nami/Scene/Terrain/Crop Lower' \\(0.1, 0.1\\)" "reach outside the raster '.*terrain_bed.asc'"
  "\\(0.05, 0.05\\) - \\(0.55, 0.35\\)" "accepted: a crop inside it")
# Map cells below the particle spacing, refused by the preflight: by --dry-run too.
nami_add_parallel_input_error_test(inundation_cell_below_spacing ${decks}/inundation_cell_below_spacing.xml
  "'Nami/Output/Inundation Maps/Cell Size' = 0.005 is below the particle spacing 0.02" "accepted: cells of at least")
add_test(NAME driver_input_error_inundation_cell_below_spacing_dry_run
  COMMAND ${expect} $<TARGET_FILE:nami> ${decks}/inundation_cell_below_spacing.xml
          ${scratch}/inundation_cell_below_spacing_dry_run "'Nami/Output/Inundation Maps/Cell Size' = 0.005")
set_tests_properties(driver_input_error_inundation_cell_below_spacing_dry_run PROPERTIES LABELS "driver"
                     ENVIRONMENT "NAMI_ARGS=--dry-run")
nami_add_parallel_input_error_test(terrain_dry ${decks}/terrain_dry.xml
  "'Nami/Scene/Terrain/Still Water Level' = 0.05" "lowest bed lies at 0.1" "accepted: a level")
nami_add_parallel_input_error_test(terrain_profile_not_increasing ${decks}/terrain_profile_not_increasing.xml
  "'Nami/Scene/Terrain/Profile X'" "entry 2 \\(0.4\\) does not exceed entry 1 \\(0.5\\)" "strictly increasing")

# A moving wall that cannot move: its table missing or malformed, a box that
# holds no wall particle, a motion that would carry it out of the domain.
configure_file(${decks}/moving_wall_table_malformed.xml.in ${configured}/moving_wall_table_malformed.xml @ONLY)
nami_add_parallel_input_error_test(moving_wall_missing_table ${decks}/moving_wall_missing_table.xml
  "'Nami/Boundaries/Moving Wall/Table File'" "cannot open 'no_such_motion.txt'" "accepted: rows 't X'")
nami_add_parallel_input_error_test(moving_wall_table_malformed ${configured}/moving_wall_table_malformed.xml
  "'Nami/Boundaries/Moving Wall/Table File'" "moving_wall_table_malformed.txt'" "times must increase strictly \\(sample 3\\)")
nami_add_parallel_input_error_test(moving_wall_empty_region ${decks}/moving_wall_empty_region.xml
  "'Nami/Boundaries/Moving Wall/Region Lower Corner' and 'Region Upper Corner' hold no wall or dummy particle")
nami_add_parallel_input_error_test(moving_wall_leaves_domain ${decks}/moving_wall_leaves_domain.xml
  "'Nami/Boundaries/Moving Wall/Motion'" "on axis 0, beyond the Domain" "accepted: a Domain holding the wall")

# Open boundaries that cannot work: a series file missing or malformed, a
# buffer thinner than the kernel support, a buffer reaching out of the domain.
foreach(deck inflow_series_malformed inflow_thin_buffer open_outlet_outside_domain)
  configure_file(${decks}/${deck}.xml.in ${configured}/${deck}.xml @ONLY)
endforeach()
nami_add_parallel_input_error_test(inflow_missing_series ${decks}/inflow_missing_series.xml
  "'Nami/Boundaries/Inflow/Series File'" "cannot open 'no_such_series.txt'" "accepted: rows 't eta' or 't eta u'")
nami_add_parallel_input_error_test(inflow_series_malformed ${configured}/inflow_series_malformed.xml
  "'Nami/Boundaries/Inflow/Series File'" "inflow_series_malformed.txt' line 3: 2 number\\(s\\)"
  "as many on every row as on the first")
nami_add_parallel_input_error_test(inflow_thin_buffer ${configured}/inflow_thin_buffer.xml
  "'Nami/Boundaries/Inflow/Buffer Layers' = 1 is thinner than the kernel support" "accepted: 0")
nami_add_parallel_input_error_test(open_outlet_outside_domain ${configured}/open_outlet_outside_domain.xml
  "'Nami/Boundaries/Open Outlet/Position' = 1.19: the plane and its buffer" "must lie inside the Domain")

# The 2D lake at rest on the benchmark-4 beach, briefly, at 1 and 2 ranks.
add_test(NAME driver_lake_at_rest_2d_ranks
  COMMAND ${NAMI_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lake_at_rest_ranks.py $<TARGET_FILE:nami>
          ${PROJECT_SOURCE_DIR}/inputs/tsunami/lake_at_rest_2d.xml ${scratch}/lake_at_rest_2d
          ${MPIEXEC_EXECUTABLE} ${NAMI_MPIEXEC_FLAGS})
set_tests_properties(driver_lake_at_rest_2d_ranks PROPERTIES LABELS "driver" PROCESSORS 2 TIMEOUT 600)
# Inundation maps on the 3D lake at rest and the 2D steady channel, at 1, 2 and 3 ranks.
add_test(NAME driver_inundation_maps_ranks
  COMMAND ${NAMI_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/inundation_maps_ranks.py $<TARGET_FILE:nami>
          ${PROJECT_SOURCE_DIR} ${scratch}/inundation_maps ${MPIEXEC_EXECUTABLE} ${NAMI_MPIEXEC_FLAGS})
set_tests_properties(driver_inundation_maps_ranks PROPERTIES LABELS "driver" PROCESSORS 2 TIMEOUT 600)
# The force of still water on a building (footprint and mesh), a sloping wedge and a
# submerged deck against hydrostatics, EISPH at 1-3 ranks and ISPH.
add_test(NAME driver_building_forces_hydrostatic
  COMMAND ${NAMI_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/building_forces_hydrostatic.py $<TARGET_FILE:nami>
          ${scratch}/building_forces ${MPIEXEC_EXECUTABLE} ${NAMI_MPIEXEC_FLAGS})
set_tests_properties(driver_building_forces_hydrostatic PROPERTIES LABELS "driver" PROCESSORS 2 TIMEOUT 600)
nami_add_parallel_input_error_test(terrain_outside_domain ${decks}/terrain_outside_domain.xml
  "Nami/Domain: 'Lower Corner' and 'Upper Corner' on axis 1" "do not hold the terrain scene"
  "-0.45 to" "accepted: a Domain holding it")
