add_subdirectory(graspctl)
