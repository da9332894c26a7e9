add_subdirectory(Gallery)
add_subdirectory(Map)
add_subdirectory(Carve)
add_subdirectory(Examples)
