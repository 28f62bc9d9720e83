# Dependency order: input <- core <- partition <- neighbors <- scene, operators <- simulation.
add_subdirectory(input)
add_subdirectory(core)
add_subdirectory(partition)
add_subdirectory(neighbors)
add_subdirectory(scene)
add_subdirectory(operators)
add_subdirectory(simulation)
