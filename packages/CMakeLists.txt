# Dependency order: input <- core <- partition <- neighbors <- scene (<- terrain), operators <- schemes <- wcsph
# <- simulation.
add_subdirectory(input)
add_subdirectory(core)
add_subdirectory(partition)
add_subdirectory(neighbors)
add_subdirectory(terrain)
add_subdirectory(scene)
add_subdirectory(operators)
add_subdirectory(io)
add_subdirectory(probes)
add_subdirectory(schemes)
add_subdirectory(wcsph)
add_subdirectory(simulation)
