add_subdirectory(quicksand)
