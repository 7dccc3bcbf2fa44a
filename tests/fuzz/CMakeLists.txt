# libFuzzer target for the mesh readers, built with clang++ beside the main
# (gcc) build: the readers need only the standard library and Eigen headers.
find_program(CLANGXX_PROGRAM NAMES clang++ clang++-14)
if(NOT CLANGXX_PROGRAM)
  message(STATUS "clang++ not found: the reader fuzzer is not built")
  return()
endif()

set(FUZZ_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_readers.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/MeshReader.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/OffReader.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/ObjReader.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/PlyReader.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/StlReader.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/ReaderSupport.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/TriMesh.cpp)
get_target_property(EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
# Both fuzzers: libFuzzer with ASan and UBSan, a UBSan finding fatal.
set(FUZZ_FLAGS -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
set(FUZZER ${CMAKE_CURRENT_BINARY_DIR}/fuzz_readers)
add_custom_command(
  OUTPUT ${FUZZER}
  COMMAND ${CLANGXX_PROGRAM} ${FUZZ_FLAGS}
          -I${PROJECT_SOURCE_DIR}/src -I${EIGEN_INCLUDE} ${FUZZ_SOURCES} -o ${FUZZER}
  DEPENDS ${FUZZ_SOURCES} ${PROJECT_SOURCE_DIR}/src/mesh/ReaderSupport.h
          ${PROJECT_SOURCE_DIR}/src/mesh/MeshReader.h ${PROJECT_SOURCE_DIR}/src/mesh/TriMesh.h
  COMMENT "Building the reader fuzzer with clang++"
  VERBATIM)
add_custom_target(fuzz_readers ALL DEPENDS ${FUZZER})

# A short fuzzing run in the test suite; new inputs go to the build tree, the
# committed seed corpus is only read. Long runs: ./run.sh fuzz SECONDS.
set(PLUSH_FUZZ_SECONDS 10 CACHE STRING "seconds of each fuzzer's run in the test suite")
set(FUZZ_OUT ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(MAKE_DIRECTORY ${FUZZ_OUT})
add_test(NAME fuzz_readers
  COMMAND ${FUZZER} -max_total_time=${PLUSH_FUZZ_SECONDS} -rss_limit_mb=1024 -timeout=5 -print_final_stats=1
          ${FUZZ_OUT} ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# It runs for a fixed time: started first, it shares the cores with the
# rest instead of running alone at the end.
set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 120 COST 1000)

# libFuzzer target for the VTP and legacy VTK inputs: readMeshFile's VTK path.
# Our code (MeshFileIO, PolyDataConversion, the core readers) is instrumented;
# the Debian VTK libraries it links are not, so a bad read inside VTK shows
# only when it faults (ASan still sees every allocation).
set(FUZZ_VTK_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_vtk_readers.cpp
  ${PROJECT_SOURCE_DIR}/filters/MeshFileIO.cxx
  ${PROJECT_SOURCE_DIR}/filters/PolyDataConversion.cxx
  ${PROJECT_SOURCE_DIR}/src/util/StagedFiles.cpp)
set(FUZZ_CORE_SOURCES ${FUZZ_SOURCES})  # the readers without their fuzzer
list(REMOVE_ITEM FUZZ_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_readers.cpp)
get_target_property(VTK_FUZZ_INCLUDE VTK::CommonCore INTERFACE_INCLUDE_DIRECTORIES)
set(VTK_FUZZ_LIBS)
foreach(lib IOXML IOXMLParser IOLegacy IOCore FiltersCore CommonExecutionModel CommonDataModel CommonCore vtksys)
  list(APPEND VTK_FUZZ_LIBS $<TARGET_FILE:VTK::${lib}>)
endforeach()
set(FUZZER_VTK ${CMAKE_CURRENT_BINARY_DIR}/fuzz_vtk_readers)
add_custom_command(
  OUTPUT ${FUZZER_VTK}
  COMMAND ${CLANGXX_PROGRAM} ${FUZZ_FLAGS}
          -I${PROJECT_SOURCE_DIR}/src -I${PROJECT_SOURCE_DIR}/filters -I${EIGEN_INCLUDE} -I${VTK_FUZZ_INCLUDE}
          ${FUZZ_VTK_SOURCES} ${FUZZ_CORE_SOURCES} ${VTK_FUZZ_LIBS} -o ${FUZZER_VTK}
  DEPENDS ${FUZZ_VTK_SOURCES} ${FUZZ_CORE_SOURCES} ${PROJECT_SOURCE_DIR}/filters/MeshFileIO.h
          ${PROJECT_SOURCE_DIR}/filters/PolyDataConversion.h
  COMMENT "Building the VTP/VTK reader fuzzer with clang++"
  VERBATIM)
add_custom_target(fuzz_vtk_readers ALL DEPENDS ${FUZZER_VTK})

# Its short run: leak stacks through VTK need the slow unwinder for the
# suppression (an aborted legacy read leaves VTK's allocations) to match.
set(FUZZ_VTK_OUT ${CMAKE_CURRENT_BINARY_DIR}/corpus_vtk)
file(MAKE_DIRECTORY ${FUZZ_VTK_OUT})
add_test(NAME fuzz_vtk_readers
  COMMAND ${FUZZER_VTK} -max_total_time=${PLUSH_FUZZ_SECONDS} -rss_limit_mb=1024 -timeout=5 -print_final_stats=1
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/vtk.dict ${FUZZ_VTK_OUT} ${CMAKE_CURRENT_SOURCE_DIR}/corpus_vtk)
set_tests_properties(fuzz_vtk_readers PROPERTIES TIMEOUT 120 COST 1000
  ENVIRONMENT "ASAN_OPTIONS=fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/vtk_lsan.supp")
