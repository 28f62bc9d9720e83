add_subdirectory(core)
add_subdirectory(input)
add_subdirectory(partition)
add_subdirectory(neighbors)
