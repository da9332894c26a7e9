add_subdirectory(Gallery)
add_subdirectory(Examples)
