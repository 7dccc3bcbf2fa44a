add_subdirectory(cli)
add_subdirectory(views)
add_subdirectory(workbench)
