cmake_minimum_required(VERSION 3.16)
project(PlushLab VERSION 0.1.0 LANGUAGES C CXX)   # C: VTK's config pulls in MPI::MPI_C

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(PLUSH_BUILD_TESTS "Build the tests and benchmarks" ON)
option(PLUSH_BUILD_FUZZER "Build the reader fuzzer with clang++ when present" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)   # NO_MODULE: skip CGAL's own FindEigen3
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersSources
  IOXML IOLegacy IOImage RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle RenderingLabel GUISupportQt ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2
  # For python/ (optional): VTK's wrapping finds Python 3 here, at the top,
  # where its imported VTK::Python target looks for Python3::Module.
  OPTIONAL_COMPONENTS Python WrappingPythonCore)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(src)
add_subdirectory(filters)
add_subdirectory(python)   # optional: the filters for Python
add_subdirectory(ui)

# cmake --install BUILD --prefix PREFIX: the programs in PREFIX/bin, the point
# network's module in PREFIX/lib/plushlab, the templates and the segmenter's
# weights in PREFIX/share/plushlab, where the programs look first
# (src/util/ShippedFiles.h).
foreach(program plushlab plushlab-workbench plushlab-render)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION bin)
  endif()
endforeach()
install(TARGETS plushlearn LIBRARY DESTINATION lib/plushlab)
install(DIRECTORY resources/templates resources/segmenter DESTINATION share/plushlab)

if(PLUSH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
