nami_add_unit_test(boundaries_wall_motion SOURCES WallMotionTest.cpp DEPENDS Nami::boundaries)
nami_add_unit_test(boundaries_moving_wall SOURCES MovingWallTest.cpp DEPENDS Nami::boundaries Nami::scene RANKS 1 2 3)
nami_add_unit_test(boundaries_inflow_series SOURCES InflowSeriesTest.cpp DEPENDS Nami::boundaries)
nami_add_unit_test(boundaries_open_boundary SOURCES OpenBoundaryTest.cpp DEPENDS Nami::boundaries Nami::scene RANKS 1 2 3)
